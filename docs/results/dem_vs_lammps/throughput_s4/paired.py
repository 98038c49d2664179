import sys,collections,statistics
rows=collections.defaultdict(dict)
for l in open(sys.argv[1]):
    f=l.split()
    if len(f)>5 and f[0].isdigit(): rows[int(f[0])][f[1]]=float(f[4])
a,b=sys.argv[2],sys.argv[3]
r=[rows[k][b]/rows[k][a] for k in sorted(rows) if a in rows[k] and b in rows[k]]
print(f"cpu_s ratio {b}/{a} per round:", " ".join(f"{x:.3f}" for x in r), " median %.3f"%statistics.median(r))
