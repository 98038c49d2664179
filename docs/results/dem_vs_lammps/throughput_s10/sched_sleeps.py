# The team threads' sleeps (switched out in state S) in a perf sched trace: count, total, median, and the
# latency from their wake-up to running again (needs sched:sched_wakeup in the trace).
import re, statistics, sys
sleeps, lat, out, wake = [], [], {}, {}
for l in open(sys.argv[1]):
    m = re.search(r'\[(\d+)\]\s+([\d.]+):\s+sched:(\w+):(.*)', l)
    if not m:
        continue
    t, ev, rest = float(m.group(2)), m.group(3), m.group(4)
    if ev == 'sched_switch':
        pc, ppid, ps, nc, npid = re.search(r'prev_comm=(\S+) prev_pid=(\d+).*prev_state=(\S+) ==> next_comm=(\S+) next_pid=(\d+)', rest).groups()
        if pc == 'dem_bench' and ps == 'S':
            out[ppid] = t
        if nc == 'dem_bench' and npid in out:
            sleeps.append((t - out.pop(npid)) * 1e6)
            if npid in wake:
                lat.append((t - wake.pop(npid)) * 1e6)
    elif ev == 'sched_wakeup':
        c, p = re.search(r'comm=(\S+) pid=(\d+)', rest).groups()
        if c == 'dem_bench':
            wake[p] = t
print(sys.argv[1], 'sleeps', len(sleeps), 'total ms', round(sum(sleeps) / 1e3, 1),
      'median us', round(statistics.median(sleeps), 1) if sleeps else '-',
      'wake-to-run median us', round(statistics.median(lat), 1) if lat else '-', 'n', len(lat))
