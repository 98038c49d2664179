# SPDX-License-Identifier: MIT
import numpy as np, sys
from pcload import load
for arm in sys.argv[1:]:
    acc={}
    for f in arm.split(','):
        t,g,st,ph=load(f); d=ph.astype(np.int64)[1000:5000]
        for tid in (0,1):
            x=d[:,tid]
            ok=(x[:,0]>0)&(x[:,1]>0)
            acc.setdefault((tid,'rows'),[]).append(np.median((x[:,1]-x[:,0])[ok]))
            ok=(x[:,6]>0)&(x[:,7]>0); acc.setdefault((tid,'end'),[]).append(np.median((x[:,7]-x[:,6])[ok]))
            if tid==1:
                ok=(x[:,2]>0)&(x[:,3]>0); acc.setdefault((tid,'early'),[]).append(np.median((x[:,3]-x[:,2])[ok]))
                ok=(x[:,4]>0)&(x[:,5]>0); acc.setdefault((tid,'apply'),[]).append(np.median((x[:,5]-x[:,4])[ok]))
            # step period: rows start to next rows start
            r0=np.sort(x[:,0][x[:,0]>0]); acc.setdefault((tid,'period'),[]).append(np.median(np.diff(r0)))
    print(arm.split(',')[0][:14], ' '.join(f"t{k[0]}.{k[1]}={np.median(v)/2.6e3:.2f}" for k,v in sorted(acc.items())))
