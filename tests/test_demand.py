"""Seeded demand: random trips (randomTrips.py) and chained ego routes (sumolib)."""

from xml.etree import ElementTree as ET


from vehiclemag.drive import scenarios
from vehiclemag.drive.demand import random_ego_route, random_trips, route_has_u_turn


def test_random_ego_route_is_seeded_long_and_u_turn_free():
    net = scenarios.get("grid_town").net_file
    a = random_ego_route(net, seed=5, min_length_m=2000.0)
    b = random_ego_route(net, seed=5, min_length_m=2000.0)
    c = random_ego_route(net, seed=6, min_length_m=2000.0)
    assert a == b and a != c
    import sumolib

    n = sumolib.net.readNet(str(net))
    assert sum(n.getEdge(e).getLength() for e in a) >= 2000.0
    for x, y in zip(a[:-1], a[1:]):  # consecutive edges are connected
        assert n.getEdge(y) in n.getEdge(x).getOutgoing()
    assert not route_has_u_turn([n.getEdge(e).getLane(0).getShape() for e in a])


def test_u_turn_detector():
    straight = [[(0, 0), (0, 100)], [(0, 105), (0, 200)]]
    right_angle = [[(0, 0), (0, 100)], [(5, 105), (100, 105)]]
    hairpin = [[(0, 0), (0, 100)], [(3.2, 100), (3.2, 0)]]
    assert not route_has_u_turn(straight)
    assert not route_has_u_turn(right_angle)
    assert route_has_u_turn(hairpin)


def test_random_trips_seeded(tmp_path):
    net = scenarios.get("spider_town").net_file
    r1 = random_trips(net, tmp_path / "a.rou.xml", seed=3, end_s=300.0, period_s=10.0)
    r2 = random_trips(net, tmp_path / "b.rou.xml", seed=3, end_s=300.0, period_s=10.0)
    v1 = [(v.get("id"), v.find("route").get("edges")) for v in ET.parse(r1).getroot().iter("vehicle")]
    v2 = [(v.get("id"), v.find("route").get("edges")) for v in ET.parse(r2).getroot().iter("vehicle")]
    assert v1 == v2 and 20 <= len(v1) <= 30  # one trip every 10 s over 300 s, minus invalid ones
    assert all(vid.startswith("bg") for vid, _ in v1)
    assert not list(tmp_path.glob("*.tmp.xml"))
