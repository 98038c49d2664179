import sys,statistics as st,collections
d=collections.defaultdict(list)
for l in open(sys.argv[1]):
    p=l.split()
    if len(p)==5 and (p[0] in ('base','inner') or p[0].startswith('b-')): d[(p[0],p[1])].append((float(p[2]),float(p[3]),p[4]))
for k,v in d.items():
    w=[x[0] for x in v]; c=[x[1] for x in v]
    print(k, 'n',len(v),'wall best %.3f med %.3f'%(min(w),st.median(w)),'cpu best %.3f med %.3f'%(min(c),st.median(c)),'hashes',set(x[2] for x in v))
