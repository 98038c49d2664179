# SPDX-License-Identifier: MIT
# Per-chunk medians of two-thread runs over one-thread runs (probe.patch files): one column per arm.
import numpy as np, sys
def load(f):
    b=open(f,'rb').read(); nch,n=np.frombuffer(b[:16],dtype=np.uint64); nch=int(nch); n=int(n)
    t=np.frombuffer(b[16:16+4*n],dtype=np.uint32).reshape(-1,nch); g=np.frombuffer(b[16+4*n:16+8*n],dtype=np.uint32).reshape(-1,nch)
    return t[1:5001],g[1:5001]
def cat(fs):
    T,G=zip(*[load(f) for f in fs]); return np.concatenate(T),np.concatenate(G)
ref=cat(sys.argv[1].split(','))
arms=[(a.split('=')[0],cat(a.split('=')[1].split(','))) for a in sys.argv[2:]]
nch=ref[0].shape[1]
print("chunk  1T_ticks  " + "  ".join(f"{n:>14s}" for n,_ in arms) + "   (ratio of medians over the one-thread runs; owner thread)")
tot=[0.0]*(len(arms)+1)
for c in range(nch):
    m=float(np.median(ref[0][:,c])); tot[0]+=m; cols=[]
    for k,(n,(t,g)) in enumerate(arms):
        sel=g[:,c]>0; mm=float(np.median(t[sel,c])); tot[k+1]+=mm
        cols.append(f"{mm/m:6.2f} (t{(int(np.median(g[sel,c]))-1)//2})".rjust(14))
    print(f"{c:5d}  {int(m):8d}  " + "  ".join(cols))
print("sum of chunk medians / one thread's: " + ", ".join(f"{n} {tot[k+1]/tot[0]:.3f}" for k,(n,_) in enumerate(arms)))
