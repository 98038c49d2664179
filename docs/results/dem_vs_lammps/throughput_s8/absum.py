import sys,collections,statistics
d=collections.defaultdict(dict)
for l in open(sys.argv[1]):
    r,L,S,T,w,h=l.split(); d[(S,T)].setdefault(L,{})[r]=float(w)
base=sys.argv[2]
for key in sorted(d):
    labs=d[key]
    for L in sorted(labs):
        a=labs[L]; b=labs[base]
        rat=[a[r]/b[r] for r in a if r in b]
        print(f"{key[0]} {key[1]}T {L:>6}: min {min(a.values()):.4f} med {statistics.median(a.values()):.4f} | per-round ratio vs {base}: med {statistics.median(rat):.3f} n={len(rat)}")
