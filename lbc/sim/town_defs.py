"""Node/road definitions of the built-in towns (metres, x east, y north).

Every road is two-way with one driving lane per direction; netconvert adds sidewalks,
crossings and (at junctions with three or more legs) traffic lights.
"""

TOWN_DEFS: dict[str, dict] = {
    # Training town: ~400 m x 330 m, 14 signalised junctions (10 T, 4 four-way), 4 corner bends.
    "town01": {
        "nodes": {
            "a0": (0, 0), "a1": (90, 0), "a2": (200, 0), "a4": (400, 0),
            "b0": (0, 110), "b1": (90, 110), "b2": (200, 110), "b3": (300, 110), "b4": (400, 110),
            "c0": (0, 220), "c1": (90, 220), "c2": (200, 220), "c3": (300, 220), "c4": (400, 220),
            "d0": (0, 330), "d1": (90, 330), "d3": (300, 330), "d4": (400, 330),
        },
        "roads": [
            ("a0", "a1"), ("a1", "a2"), ("a2", "a4"), ("a4", "b4"), ("b4", "c4"), ("c4", "d4"),
            ("d4", "d3"), ("d3", "d1"), ("d1", "d0"), ("d0", "c0"), ("c0", "b0"), ("b0", "a0"),
            ("a1", "b1"), ("b1", "c1"), ("c1", "d1"), ("a2", "b2"), ("b2", "c2"),
            ("b3", "c3"), ("c3", "d3"), ("b0", "b1"), ("b1", "b2"), ("b2", "b3"), ("b3", "b4"),
            ("c0", "c1"), ("c1", "c2"), ("c2", "c3"), ("c3", "c4"),
        ],
    },
    # Test town: ~200 m x 190 m, 6 signalised T-junctions, 4 corner bends.
    "town02": {
        "nodes": {
            "e0": (0, 0), "e1": (70, 0), "e2": (200, 0),
            "f0": (0, 90), "f1": (70, 90), "f2": (140, 90), "f3": (200, 90),
            "g0": (0, 190), "g2": (140, 190), "g3": (200, 190),
        },
        "roads": [
            ("e0", "e1"), ("e1", "e2"), ("e2", "f3"), ("f3", "g3"), ("g3", "g2"), ("g2", "g0"),
            ("g0", "f0"), ("f0", "e0"), ("e1", "f1"), ("f0", "f1"), ("f1", "f2"), ("f2", "f3"),
            ("f2", "g2"),
        ],
    },
}

ROAD_SPEED_MPS = 13.89  # 50 km/h urban limit
CAR_CLASS = "passenger"  # the SUMO vehicle class of every car, the ego included
LANE_WIDTH_M = 3.5
SIDEWALK_WIDTH_M = 2.0
# netconvert starts a crossing at the road's edge, and SUMO's pedestrians wait for their signal at its start:
# with their centre on the kerb line, half of their body stood in the lane, 0.3 m from the side of a car on the
# lane centre, and the learned agents drove into them. Every prepared net's
# crossings are lengthened (lbc/sim/towns.py) by this much at both ends, so a waiting pedestrian stands on the kerb.
CROSSING_SETBACK_M = 0.5
