"""Scene graphs and task plans between data/tray_init.json and data/tray_goal.json."""
import json

import pytest

import srp

TABLE = "table"


def _supports(graph):
    """{child object id: (relation, parent object id or 'table')} from the on/in edges."""
    nodes = graph.nodes()
    out = {}
    for e in graph.edges():
        if e.relation in (srp.SRP_REL_ON, srp.SRP_REL_IN):
            child, parent = nodes[e.from_], nodes[e.to]
            if child.kind == srp.SRP_NODE_OBJECT:
                out[child.object_id] = (e.relation, TABLE if parent.kind == srp.SRP_NODE_TABLE
                                        else parent.object_id)
    return out


@pytest.fixture
def tray(data):
    with srp.Scene.load_json(data / "tray_init.json") as i, srp.Scene.load_json(data / "tray_goal.json") as g:
        yield i, g


def test_graphs(catalog, tray):
    init, goal = tray
    with srp.SceneGraph.build(catalog, init) as gi, srp.SceneGraph.build(catalog, goal) as gg:
        assert gi.node(0).kind == srp.SRP_NODE_TABLE and gi.node(0).name == "table"
        assert all(r == (srp.SRP_REL_ON, TABLE) for r in _supports(gi).values())
        goal_support = _supports(gg)
        assert goal_support[2] == (srp.SRP_REL_IN, 1)   # plate in tray
        assert goal_support[3] == (srp.SRP_REL_ON, 2)   # bowl on plate
        doc = json.loads(gg.to_json())
        assert len(doc["nodes"]) == gg.node_count() and len(doc["edges"]) == gg.edge_count()
        assert gg.to_dot().lstrip().startswith(("digraph", "graph", "strict"))
    opts = srp.SceneGraphOptions(near_pairs=[(1, 6)], near_factor=1.0)
    with srp.SceneGraph.build(catalog, init, opts) as gn:
        assert any(n.kind == srp.SRP_NODE_VIRTUAL for n in gn.nodes())


def _replay(init_support, plan):
    state = dict(init_support)
    holding = None
    for a in plan.actions():
        if a.relation == srp.SRP_REL_HOLDING:
            assert holding is None and a.object_id in state
            holding = a.object_id
            del state[a.object_id]
        elif a.relation in (srp.SRP_REL_ON, srp.SRP_REL_IN):
            assert holding == a.object_id
            state[a.object_id] = (a.relation, TABLE if a.target_is_table else a.target_id)
            holding = None
        elif a.relation == srp.SRP_REL_NEAR:
            assert holding == a.object_id
            holding = None
            state[a.object_id] = None  # placed near a parent: its support is the parent's region
    assert holding is None
    return state


@pytest.mark.parametrize("planner", [srp.SRP_PLANNER_ASTAR, srp.SRP_PLANNER_BFS])
def test_plan_tray(catalog, tray, planner, tmp_path):
    init, goal = tray
    with srp.SceneGraph.build(catalog, init) as gi, srp.SceneGraph.build(catalog, goal) as gg:
        init_support, goal_support = _supports(gi), _supports(gg)
    opts = srp.PlanOptions(planner=planner, time_limit_s=20)
    with srp.plan(catalog, init, goal, options=opts) as p:
        n = len(p)
        assert n >= 4 and n % 2 == 0
        final = _replay(init_support, p)
        for child, rel in goal_support.items():
            assert final.get(child, rel) in (rel, None), (child, rel, final.get(child))
        assert any(a.establishes_goal for a in p.actions())
        name, oid = p.action_arg(0, 0)
        assert oid == p.action(0).object_id and name
        st = p.stats()
        assert st.expanded > 0 and st.ground_actions > 0
        assert "(:goal" in p.problem_pddl()
        p.write_pddl(tmp_path / "pddl")
        assert (tmp_path / "pddl" / "domain.pddl").exists() and (tmp_path / "pddl" / "problem.pddl").exists()
        with pytest.raises(srp.InvalidArgError):
            p.action(n)


def test_plan_with_domain_and_near(catalog, tray, tmp_path):
    init, goal = tray
    with srp.Domain.default() as d:
        text = d.to_pddl()
        assert "(define (domain" in text
        (tmp_path / "d.pddl").write_text(text)
    with srp.Domain.load(tmp_path / "d.pddl") as d2:
        opts = srp.PlanOptions(graph=srp.SceneGraphOptions(), goal_near_pairs=[(2, 4)])
        with srp.plan(catalog, init, goal, d2, opts) as p:
            assert any(a.near_parent_id == 2 for a in p.actions())
    with srp.plan(catalog, goal, goal) as same:
        assert len(same) == 0


def test_plan_bad_input(catalog, tray, tmp_path):
    init, goal = tray
    with pytest.raises(srp.NoSolutionError):
        with srp.Scene.create([goal.get(0)[:2], (5, goal.get(1).pose)], goal.intrinsics(),
                              goal.camera_from_table()) as g2:
            srp.plan(catalog, init, g2)  # the cup (5) is not in the initial scene
    (tmp_path / "bad.pddl").write_text("(define (domain x) (:action")
    with pytest.raises(srp.FormatError):
        srp.Domain.load(tmp_path / "bad.pddl")
    with pytest.raises(srp.NotFoundError):
        srp.Domain.load(tmp_path / "none.pddl")
    with pytest.raises(srp.InvalidArgError, match="planner"):
        srp.plan(catalog, init, goal, options=srp.PlanOptions(planner=9))
    with pytest.raises(srp.InvalidArgError, match="pairs"):
        srp.PlanOptions(goal_near_pairs=[1, 2, 3])
    with pytest.raises(srp.InvalidArgError, match="srp.Domain"):
        srp.plan(catalog, init, goal, domain="x")


def test_declared_goal_and_pddl_problem(catalog, tray):
    init, _ = tray
    with srp.SceneGraph.build(catalog, init) as gi:
        init_support = _supports(gi)
    text = '[{"in": ["plate", "tray"]}, {"on": ["bowl", "plate"]}, {"on_table": "mug"}]'
    with srp.Goal.parse(catalog, text) as goal:
        assert len(goal) == 3
        assert goal.relation(0) == (srp.SRP_GOAL_IN, 2, 1)
        opts = srp.PlanOptions(planner=srp.SRP_PLANNER_LAZY, max_state_bytes=1 << 26)
        with srp.plan_goal(catalog, init, goal, options=opts) as p:
            final = _replay(init_support, p)
            assert final[2] == (srp.SRP_REL_IN, 1) and final[3] == (srp.SRP_REL_ON, 2)
            assert len(p) == 4 and p.stats().plan_cost == 4
            problem_text = p.problem_pddl()
    with srp.Goal.create([(srp.SRP_GOAL_IN, 4, 1), (srp.SRP_GOAL_ON, 4, 2)]) as bad:
        with pytest.raises(srp.NoSolutionError, match="both"):
            srp.plan_goal(catalog, init, bad)
    with srp.Goal.create([]) as empty, srp.plan_goal(catalog, init, empty) as p:
        assert len(p) == 0
    with srp.Domain.default() as d, srp.Problem.parse(d, problem_text) as pr:
        with srp.plan_pddl(d, pr, srp.PlanOptions(planner=srp.SRP_PLANNER_BFS)) as p:
            assert len(p) == 4
        with pytest.raises(srp.FormatError, match="unknown object"):
            srp.Problem.parse(d, problem_text.replace("(ontable mug)", "(ontable spoon)"))
