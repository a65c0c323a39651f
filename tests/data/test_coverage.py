import numpy as np

from lbc.data.coverage import PassageCounts, route_passages, town_passages
from lbc.sim.routes import random_route, shortest_route


def test_town_passages_hold_every_route_passage_and_no_turnaround(town01_map):
    passages = set(town_passages(town01_map))
    assert ("b0a0", "a0a1") in passages and ("a1a0", "a0b0") in passages  # the corner at a0, both ways
    assert ("a0a1", "a1a0") not in passages  # a U-turn
    for seed in range(5):
        route = random_route(town01_map, np.random.default_rng(seed))
        assert set(route_passages(route)) <= passages


def test_counts_take_only_the_passages_the_car_left(town01_map):
    route = shortest_route(town01_map, "a0a1", "c3c4")
    counts = PassageCounts(town01_map)
    first, second = route.junctions[:2]
    counts.add(route, (first.s_exit_m + second.s_exit_m) / 2)  # left the first junction, not the second
    assert counts.counts[route_passages(route)[0]] == 1
    assert all(counts.counts[p] == 0 for p in route_passages(route)[1:])
    counts.add_meta({"route_edges": list(route.edges), "route_completion": 1.0})
    assert [counts.counts[p] for p in route_passages(route)] == [2] + [1] * (len(route.junctions) - 1)
    counts.add_meta({"route_edges": ["nope"], "route_completion": 1.0})  # another net's route adds nothing
    counts.add_meta({"kind": "expert"})


def test_rare_routes_enter_a_rare_passage_early(town01_map):
    counts = PassageCounts(town01_map)
    counts.counts = dict.fromkeys(counts.counts, 5)
    counts.counts[("b0a0", "a0a1")] = 0  # the one passage nobody drove
    assert counts.rare() == {("b0a0", "a0a1")}
    for seed in range(3):
        route = random_route(town01_map, np.random.default_rng(seed), 300.0, 1000.0,
                             accept=lambda r: counts.passes_rare_within(r, 250.0))
        k = route_passages(route).index(("b0a0", "a0a1"))
        assert route.junctions[k].s_entry_m <= 250.0
        assert not counts.passes_rare_within(route, route.junctions[k].s_entry_m - 0.1)
