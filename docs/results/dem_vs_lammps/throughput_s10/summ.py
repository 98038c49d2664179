import collections,statistics,sys
d=collections.defaultdict(dict)
for l in open(sys.argv[1]):
    r,L,T,b,lp,h=l.split(); d[(int(r),T)][L]=(float(b),float(lp))
labels=sorted({L for v in d.values() for L in v})
for T in sorted({t for (_,t) in d}):
    for L in labels:
        bs=[v[L][0] for (r,t),v in d.items() if t==T and L in v]; ls=[v[L][1] for (r,t),v in d.items() if t==T and L in v]
        print(T, L, 'n', len(bs), 'best block', min(bs), 'median block', statistics.median(bs), 'best loop', min(ls), 'median loop', statistics.median(ls))
    ref=labels[0]
    for L in labels[1:]:
        rs=[v[L][0]/v[ref][0] for (r,t),v in d.items() if t==T and L in v and ref in v]
        rl=[v[L][1]/v[ref][1] for (r,t),v in d.items() if t==T and L in v and ref in v]
        print(T, L+'/'+ref, 'median per-round ratio block', round(statistics.median(rs),3), 'loop', round(statistics.median(rl),3))
