import collections,statistics,sys
d=collections.defaultdict(list)
for l in open(sys.argv[1]):
    f=l.split()
    if len(f)>5 and f[0].isdigit(): d[f[1]].append((float(f[2]),float(f[4])))
for k,v in d.items():
    ps=[a for a,b in v]; cs=[b for a,b in v]
    print(k,'n=%d best %.4g med %.4g  cpu_s best %.3f med %.3f'%(len(v),max(ps),statistics.median(ps),min(cs),statistics.median(cs)))
