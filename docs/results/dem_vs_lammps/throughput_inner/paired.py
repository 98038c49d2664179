import sys,statistics as st
L=[l.split() for l in open(sys.argv[1]) if l.startswith('b-')]
col=int(sys.argv[2])  # 2 wall, 3 cpu
b=[float(x[col]) for x in L if x[0]=='b-innerbase']; i=[float(x[col]) for x in L if not x[0]=='b-innerbase']
r=[y/x for x,y in zip(b,i)]
print('per-round ratio inner/main (col %d): median %.3f'%(col,st.median(r)), ['%.3f'%x for x in r])
