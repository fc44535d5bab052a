"""workflows.sweeps.provenance: a product records how it was made, and knows when its inputs changed."""

import json

from workflows.publish import verdicts as v
from workflows.publish.scorecard import evaluate
from workflows.sweeps.provenance import INPUT_ROOTS, changed_inputs, input_blobs, record


def test_a_record_holds_command_commit_machine_date_and_inputs():
    r = record()
    assert {"command", "written_at_commit", "tree_dirty", "machine", "written", "inputs"} <= r.keys()
    assert r["machine"]["cores"] >= 1 and r["written"][:2] == "20"
    assert "decks/chute.in" in r["inputs"] and "workflows/geometry/drum_shapes.py" in r["inputs"]
    assert all(any(p.startswith(root + "/") for root in INPUT_ROOTS) for p in r["inputs"])


def test_unchanged_inputs_are_not_stale_and_a_changed_blob_is_named():
    blobs = input_blobs()
    assert changed_inputs({"inputs": blobs}) == []
    edited = {**blobs, "decks/chute.in": "0" * 40}
    assert changed_inputs({"inputs": edited}) == ["decks/chute.in"]
    assert changed_inputs({}) is None


def test_the_scorecard_calls_a_product_with_changed_inputs_stale(tmp_path):
    index = tmp_path / "results" / "s" / "index.csv"
    index.parent.mkdir(parents=True)
    index.write_text("key,vs,mu_global,status\n" + "".join(f"k{i},0.05,{mu},ok\n" for i, mu in
                                                             enumerate((0.35, 0.36, 0.37))))
    claim = {"id": "x", "study": "003", "quantity": "mu", "published": 0.36, "citation": "Table 2",
             "command": "make sweep", "kind": "value", "resolution_relative": 0.1, "key": "mu_global",
             "select": {"vs": 0.05}, "source": "results/s/index.csv"}
    provenance = index.parent / "provenance.json"
    provenance.write_text(json.dumps({"inputs": input_blobs()}))
    assert evaluate(claim, tmp_path)["verdict"] == v.AGREES
    provenance.write_text(json.dumps({"inputs": {**input_blobs(), "postprocess/runout.py": "0" * 40}}))
    row = evaluate(claim, tmp_path)
    assert row["verdict"] == v.STALE and row["notes"]["changed inputs"] == ["postprocess/runout.py"]
    assert row["measured"] == 0.36


def test_a_change_proved_equivalent_is_not_stale_and_one_after_it_is(monkeypatch):
    import workflows.sweeps.provenance as provenance

    now = input_blobs()
    path = "decks/chute.in"
    # the product read blob "a"; a fingerprint proved a -> b -> (today's) equal in outputs
    monkeypatch.setattr(provenance, "_equivalences", lambda: [
        {"path": path, "before": "a" * 40, "after": "b" * 40},
        {"path": path, "before": "b" * 40, "after": now[path]}])
    assert changed_inputs({"inputs": {path: "a" * 40}}) == []
    # a blob the chain does not reach from is a change
    assert changed_inputs({"inputs": {path: "c" * 40}}) == [path]
    # an equivalence of another file proves nothing about this one
    monkeypatch.setattr(provenance, "_equivalences", lambda: [
        {"path": "decks/psm.in", "before": "a" * 40, "after": now[path]}])
    assert changed_inputs({"inputs": {path: "a" * 40}}) == [path]
