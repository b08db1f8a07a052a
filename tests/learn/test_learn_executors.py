"""Executors: chunking, order, and identical learning with 1 worker, 2 processes and Dask."""

import pytest
from learn_helpers import SMALL, comparable, new_run

from zmpwalk.errors import InvalidParameter
from zmpwalk.learn.driver import drive
from zmpwalk.learn.evaluators import FAKE, fake_batch
from zmpwalk.learn.executors import (
    DaskExecutor,
    ProcessExecutor,
    SerialExecutor,
    chunks,
    make_executor,
)


def test_chunks_cover_in_order():
    items = list(range(17))
    for n in (1, 2, 3, 4, 16, 17, 40):
        parts = chunks(items, n)
        assert [x for p in parts for x in p] == items and all(parts) and len(parts) <= n
    assert chunks([], 3) == []


def _learned(executor):
    run = new_run(SMALL)
    drive([run], executor)
    return comparable(run.result())


@pytest.fixture(scope="module")
def reference():
    return _learned(SerialExecutor(FAKE))


def test_process_pool_gives_the_same_result(reference):
    with ProcessExecutor(2, FAKE) as ex:
        trials = [new_run().scenario.trial((0.25 + 0.001 * i, 0, 0, 0, 0)) for i in range(9)]
        assert ex.evaluate(trials) == fake_batch(trials)  # order kept across chunks
        assert _learned(ex) == reference


@pytest.mark.parametrize("processes", [False, True])
def test_dask_local_cluster_gives_the_same_result(reference, processes):
    from distributed import Client, LocalCluster

    where = {"host": "127.0.0.1"} if processes else {}  # threads: in-process transport
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=processes, dashboard_address=None,
                      **where) as cluster, Client(cluster) as client:
        ex = DaskExecutor(client, FAKE)
        assert ex.workers == 2 and "dask" in ex.describe()
        assert _learned(ex) == reference


def test_dask_by_address(reference):
    from distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, protocol="tcp://",
                      host="127.0.0.1", dashboard_address=None) as cluster:
        ex = make_executor(scheduler=cluster.scheduler_address, evaluator=FAKE)
        try:
            assert _learned(ex) == reference
        finally:
            ex.close()


def test_bad_executor_arguments():
    with pytest.raises(InvalidParameter, match="workers = 0 is out of range"):
        make_executor(0, evaluator=FAKE)
    with pytest.raises(InvalidParameter, match="is not of the form 'module:function'"):
        SerialExecutor("nope")
    with pytest.raises(InvalidParameter, match="cannot be imported"):
        SerialExecutor("zmpwalk.nothing:here")
    with pytest.raises(InvalidParameter, match="cannot be reached"):
        DaskExecutor("tcp://127.0.0.1:9", FAKE, connect_timeout_s=1.0)


def test_repeated_trials_are_evaluated_once():
    t1 = ("nao-v5", 0.1, 0.6, (0.25, 0.0, -0.002, 0.0, 0.0), 10.0)
    t2 = ("nao-v5", 0.1, 0.6, None, 10.0)
    seen = []
    ex = SerialExecutor(FAKE)
    real = ex._evaluate
    ex._evaluate = lambda trials: (seen.append(list(trials)), real(trials))[1]
    first = ex.evaluate([t1, t2, t1])
    assert seen == [[t1, t2]] and first[0] == first[2] == fake_batch([t1])[0]
    again = ex.evaluate([("nao-v5", 0.1, 0.6, [0.25, 0, -0.002, 0, 0], 10), t2])  # same trials
    assert len(seen) == 1 and again == first[::2][:1] + first[1:2]
    assert ex.cache_hits == 3
    again[0]["terms"]["sum_tau2"] = -1.0  # callers get copies, the cache stays intact
    assert ex.evaluate([t1])[0] == first[0]
