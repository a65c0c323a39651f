import json, sys, collections
for f in sys.argv[1:]:
    rs=[json.loads(l) for l in open(f+'/episodes.jsonl')]
    fails=collections.Counter()
    for r in rs:
        if r['success']: continue
        fails[r['collisions'][0]['kind'] if r['failure']=='collision' else r['failure']]+=1
    km=sum(r['distance_m'] for r in rs)/1000; red=sum(len(r['red_lights']) for r in rs)
    by=collections.Counter(); 
    for r in rs: by[r['seed']]+=r['success']
    print(f.split('/')[-1], f"{sum(r['success'] for r in rs)}/{len(rs)}", dict(by), dict(fails), f"red {red}", f"km {km:.2f}", f"red/10km {10*red/km:.1f}", f"completion {sum(r['route_completion'] for r in rs)/len(rs):.3f}", f"wall {sum(r['wall_s'] for r in rs):.0f}")
