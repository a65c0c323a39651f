# as run (python docs/results/cpu-session20/step_profile.py 1, from /work/main, beside a 2-worker benchmark): one
# distillation step of the cpu profile timed in parts, then torch.profiler over 3 steps; output step_profile.txt
import time, torch, sys
from pathlib import Path
from lbc.profiles import get_profile
from lbc.data.dataset import DrivingFrames, load_episodes
from lbc.train.common import build_net, epoch_batches, make_loader, to_device
from lbc.train.distill import CameraLoss
torch.set_num_threads(int(sys.argv[1]) if len(sys.argv) > 1 else 1)
profile = get_profile("cpu")
eps = load_episodes(Path("runs/cpu/data"), profile)
ds = DrivingFrames(eps, profile, bev=True, rgb=True, need_future=False, augment_rgb=True, thin_waits=True, side_view_share=0.5)
loader = make_loader(ds, epoch_batches(len(ds), 32, 0, 0)[:12], 0)
t=time.perf_counter(); batches=[b for b in loader]; tl=(time.perf_counter()-t)/12
print("loader (in-process) s/batch", round(tl,3), {k: tuple(v.shape) for k,v in batches[0].items() if hasattr(v,'shape')})
teacher = build_net("privileged", profile).eval()
student = build_net("camera", profile)
opt = torch.optim.Adam(student.parameters(), 1e-4)
loss = CameraLoss(profile, teacher, "all", 0.25)
def tm(f, n=8):
    f(); t=time.perf_counter()
    for i in range(n): f()
    return (time.perf_counter()-t)/n
b = batches[0]
with torch.no_grad():
    print("teacher fwd s/batch", round(tm(lambda: teacher(b["bev"], b["speed"])),3))
    print("student fwd (no grad) s/batch", round(tm(lambda: student(b["rgb"], b["speed"])),3))
def step():
    l = loss(student, b, image_space=False, train=True).mean(); opt.zero_grad(); l.backward(); opt.step()
print("full step (teacher+student fwd/bwd+adam) s/batch", round(tm(step),3))
def fb():
    out = student(b["rgb"], b["speed"]); l = out.abs().mean(); opt.zero_grad(); l.backward()
print("student fwd+bwd s/batch", round(tm(fb),3))
from torch.profiler import profile as P, ProfilerActivity
with P(activities=[ProfilerActivity.CPU]) as p:
    for i in range(3): step()
print(p.key_averages().table(sort_by="self_cpu_time_total", row_limit=18))
