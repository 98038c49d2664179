# SPDX-License-Identifier: MIT
# Reader of probe.patch's GOUGE_PC files (used by phcmp.py and gap.py).
import numpy as np


def load(f):
    """A probe.patch file: per (step, chunk) ticks and tags (1 + 2 thread + foreign), chunk start ticks, and per
    (step, thread) phase stamps (0/1 rows, 2/3 early end pass, 4/5 handed-over pairs, 6/7 end pass)."""
    b=open(f,'rb').read(); o=0
    nch,n=np.frombuffer(b[:16],dtype=np.uint64); nch=int(nch); n=int(n); o=16
    t=np.frombuffer(b[o:o+4*n],dtype=np.uint32).reshape(-1,nch); o+=4*n
    g=np.frombuffer(b[o:o+4*n],dtype=np.uint32).reshape(-1,nch); o+=4*n
    st=np.frombuffer(b[o:o+8*n],dtype=np.uint64).reshape(-1,nch); o+=8*n
    m=int(np.frombuffer(b[o:o+8],dtype=np.uint64)[0]); o+=8
    ph=np.frombuffer(b[o:o+8*m],dtype=np.uint64).reshape(-1,2,8)
    return t,g,st,ph
