import numpy as np, cv2, math
from lbc.sim.roadmap import load_roadmap
from lbc.sim.towns import resolve_town
from lbc.geometry import ego_to_world
from lbc.sensors.camera import CameraRenderer, CameraConfig
from lbc.sensors.camera_demo import demo_snapshot, pose_before_stop_line
rm = load_roadmap(resolve_town("town01").net_path)
pose = pose_before_stop_line(rm, 0, 35.0)
imgs = []
for cfg in (CameraConfig(), CameraConfig(width_px=192, height_px=96)):
    r = CameraRenderer(rm, cfg)
    row = []
    for rel_yaw, v in ((math.pi/2, 1.3), (0.0, 1.3), (math.pi, 1.3), (math.pi/2, 0.0), (math.pi/4, 1.3)):
        peds = []
        for k, (x, y) in enumerate([(7.0, 0.0), (9.0, 3.0), (6.0, -2.5)]):
            xy = ego_to_world(np.array([[x, y]]), pose)[0]
            peds.append([xy[0], xy[1], pose[2] + rel_yaw, 0.5, 0.5, v])
        import dataclasses; snap = dataclasses.replace(demo_snapshot(rm, ego_pose=pose, n_vehicles=0, n_pedestrians=0), pedestrians=np.array(peds))
        im = r.render(snap)
        row.append(cv2.resize(im, (384, 192), interpolation=cv2.INTER_NEAREST))
    imgs.append(np.concatenate(row, 0))
cv2.imwrite("/tmp/pedview.png", cv2.cvtColor(np.concatenate(imgs, 1), cv2.COLOR_RGB2BGR))
