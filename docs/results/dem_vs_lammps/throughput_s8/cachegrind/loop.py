# Ir, D1mr, DLmr of a cachegrind file, without the set-up (checkpoint read, parsing, hashing, process start)
import re, subprocess, sys
SETUP = re.compile(r"(^|[^a-z])main$|_M_construct|state_hash|::load|istream|streambuf|ifstream|_dl_|ld-linux|"
                   r"operator new|malloc|free|std::locale|ios_base|basic_ios|read_|Simulation::Simulation|Impl::Impl|"
                   r"strtod|__libc|_IO_|getdelim|memcmp")
out = subprocess.run(["cg_annotate", "--show=Ir,D1mr,D1mw,DLmr,DLmw", "--sort=Ir", "--threshold=0", sys.argv[1]],
                     capture_output=True, text=True).stdout
tot = [0, 0, 0]; setup = [0, 0, 0]
for line in out.splitlines():
    if "PROGRAM TOTALS" in line or "events annotated" in line: continue
    m = re.match(r"^\s*((?:(?:[\d,]+|\.)(?:\s+\([^)]*\))?\s+){5})(\S.*)$", line)
    if not m: continue
    nums = re.findall(r"([\d,]+|\.)(?:\s+\([^)]*\))?", m.group(1))
    if len(nums) != 5: continue
    v = [int(x.replace(",", "")) if x != "." else 0 for x in nums]
    vals = [v[0], v[1] + v[2], v[3] + v[4]]
    name = m.group(2).split(":", 1)[-1]
    for i in range(3): tot[i] += vals[i]
    if SETUP.search(name):
        for i in range(3): setup[i] += vals[i]
print(sys.argv[1], "loop instructions %d D1_misses %d L2_misses %d (set-up excluded: %d instructions)" %
      (tot[0] - setup[0], tot[1] - setup[1], tot[2] - setup[2], setup[0]))
