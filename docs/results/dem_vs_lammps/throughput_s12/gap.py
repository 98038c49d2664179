# SPDX-License-Identifier: MIT
import numpy as np, sys
from pcload import load
for f in sys.argv[1:]:
    t,g,st,ph=load(f); d=ph.astype(np.int64)
    for tid in (0,1):
        gaps=[];firsts=[];lasts=[]
        # map each rows interval to chunks whose start lies inside
        for s in range(1000,5000):
            r0,r1=d[s,tid,0],d[s,tid,1]
            if not (r0 and r1): continue
            # chunks of this thread in some step row: find by time
            m=(g>0)&(((g-1)//2)==tid)
            # restrict to rows near s (steps index may differ): search window
            lo=max(0,s-20); hi=min(len(st),s+20)
            sub=st[lo:hi].astype(np.int64); tk=t[lo:hi].astype(np.int64); mm=m[lo:hi]
            inside=mm&(sub>=r0)&(sub<r1)
            if not inside.any(): continue
            gaps.append((r1-r0)-tk[inside].sum())
            firsts.append(sub[inside].min()-r0); lasts.append(r1-(sub[inside]+tk[inside]).max())
        print(f, 'tid',tid,'rows-minus-chunks us', np.median(gaps)/2600, 'before first chunk', np.median(firsts)/2600, 'after last', np.median(lasts)/2600)
