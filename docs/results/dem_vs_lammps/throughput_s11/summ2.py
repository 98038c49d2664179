import collections,statistics as st,sys
d=collections.defaultdict(list)
for l in open(sys.argv[1]):
    p=l.split()
    if len(p)<6: continue
    d[p[1]].append((float(p[3]),float(p[4]),float(p[5])))
for L,v in d.items():
    lp=sorted(x[0] for x in v); bl=sorted(x[1] for x in v)
    print(f"{L:10s} n={len(v)} loop best {lp[0]:.1f} 2nd {lp[1]:.1f} med {st.median(lp):.1f} | block best {bl[0]:.1f} med {st.median(bl):.1f}")
