import sys,re
# time both dem_bench threads (the two busiest) are on the same CPU, from sched_switch: a thread is "on" cpu c from switch-in to switch-out
ev=[]
for l in open(sys.argv[1]):
    m=re.search(r'\[(\d+)\]\s+([\d.]+):\s+sched:sched_switch:.*prev_comm=(\S+) prev_pid=(\d+).*prev_state=(\S+) ==> next_comm=(\S+) next_pid=(\d+)', l)
    if m: ev.append((float(m.group(2)), int(m.group(1)), m.group(3), m.group(4), m.group(5), m.group(6), m.group(7)))
pids={}
for t,c,pc,pp,ps,nc,np_ in ev:
    if nc=='dem_bench': pids[np_]=pids.get(np_,0)+1
top=sorted(pids,key=pids.get)[-2:]
last_cpu={}; t0=ev[0][0]; tl=[]; prev=None; same=0.0; lt=None
runnable={}
for t,c,pc,pp,ps,nc,np_ in ev:
    if np_ in top: last_cpu[np_]=c
    s = len(top)==2 and all(p in last_cpu for p in top) and last_cpu[top[0]]==last_cpu[top[1]]
    if lt is not None and prev: same+=t-lt
    if s!=prev: tl.append((round((t-t0)*1e3,1), s))
    prev=s; lt=t
print(sys.argv[1], 'threads', top, 'span ms', round((ev[-1][0]-t0)*1e3,1), 'same-cpu ms', round(same*1e3,1), tl[:10])
