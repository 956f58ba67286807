#!/usr/bin/python3
"""The peers' Kriging fit and prediction, timed as bench_kriging times pantopt's.

  kriging_peers.py PEER [--libs ot,sk] [--dims 2,3,5] [--sizes 1000,2000] [--timeout 300]

PEER is the folder with kriging_bench.py and data/ (../shared/bench). The models are those of
PEER/kriging_bench.py (its fit setup is imported, not copied: OpenTURNS KrigingAlgorithm and
scikit-learn GaussianProcessRegressor, Matern 5/2, anisotropic, constant mean, one optimiser
start, length-scale bounds [0.01, 2] x range); in addition to its fit and mean + variance
prediction times this also times the prediction of the mean alone. One child process per fit
(killed after --timeout s). Prints one JSON object per fit on stdout: lib, d, n, status, fit_s,
predict_s (mean and variance), predict_mean_s, rmse, loglik; first a row "gemm" with the rate of
a 2000 x 2000 matrix product through numpy's BLAS (GFlop/s) and the load average.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np


def job(peer, lib, d, n):
    sys.path.insert(0, peer)
    import warnings
    warnings.filterwarnings("ignore")
    import kriging_bench as kb
    data = os.path.join(peer, "data")
    x, y = kb.load(os.path.join(data, f"d{d}_train_n{n}.csv"))
    xt, yt = kb.load(os.path.join(data, f"d{d}_test.csv"))
    rng = x.max(0) - x.min(0)
    if lib == "ot":
        import openturns as ot
        ot.Log.Show(ot.Log.ERROR)
        t0 = time.perf_counter()
        cov = ot.MaternModel(list(0.5 * rng), [float(np.std(y))], 2.5)
        algo = ot.KrigingAlgorithm(ot.Sample(x), ot.Sample(y[:, None]), cov,
                                   ot.ConstantBasisFactory(d).build())
        algo.setOptimizationBounds(ot.Interval([0.01] * d, list(2.0 * rng)))
        algo.run()
        res = algo.getResult()
        t_fit = time.perf_counter() - t0
        s = ot.Sample(xt)
        t0 = time.perf_counter()
        np.array(res.getConditionalMean(s)).ravel()
        t_mean = time.perf_counter() - t0
        t0 = time.perf_counter()
        mu = np.array(res.getConditionalMean(s)).ravel()
        np.array(res.getConditionalMarginalVariance(s)).ravel()
        t_pred = time.perf_counter() - t0
        cm = res.getCovarianceModel()
        ll = float(algo.getReducedLogLikelihoodFunction()(cm.getScale())[0])
    else:
        from sklearn.gaussian_process import GaussianProcessRegressor
        from sklearn.gaussian_process.kernels import ConstantKernel, Matern
        t0 = time.perf_counter()
        k = ConstantKernel(1.0, (1e-3, 1e3)) * Matern(0.5 * rng, [(0.01, 2 * r) for r in rng], nu=2.5)
        gp = GaussianProcessRegressor(k, alpha=1e-10, normalize_y=True,
                                      n_restarts_optimizer=0).fit(x, y)
        t_fit = time.perf_counter() - t0
        t0 = time.perf_counter()
        gp.predict(xt)
        t_mean = time.perf_counter() - t0
        t0 = time.perf_counter()
        mu, _ = gp.predict(xt, return_std=True)
        t_pred = time.perf_counter() - t0
        ll = float(gp.log_marginal_likelihood_value_ - len(y) * np.log(np.std(y)))
    print(json.dumps({"status": "ok", "lib": lib, "d": d, "n": n, "fit_s": t_fit,
                      "predict_s": t_pred, "predict_mean_s": t_mean,
                      "rmse": float(np.sqrt(np.mean((yt - mu) ** 2))), "loglik": ll}))


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "job":
        job(sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]))
        return
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("peer")
    ap.add_argument("--libs", default="ot,sk")
    ap.add_argument("--dims", default="2,3,5")
    ap.add_argument("--sizes", default="1000,2000")
    ap.add_argument("--timeout", type=float, default=300.0)
    a = ap.parse_args()
    peer = os.path.abspath(a.peer)
    # The machine's GEMM rate through numpy's BLAS (OpenBLAS here), the floor for the flop counts.
    x = np.random.default_rng(1).random((2000, 2000))
    x @ x
    t0 = time.perf_counter()
    for _ in range(3):
        x @ x
    gflops = 3 * 2 * 2000.0 ** 3 / (time.perf_counter() - t0) / 1e9
    print(json.dumps({"lib": "gemm", "status": "info", "gemm_gflops_2000": gflops,
                      "load": open("/proc/loadavg").read().split()[:3]}), flush=True)
    for d in a.dims.split(","):
        for n in a.sizes.split(","):
            for lib in a.libs.split(","):
                cmd = [sys.executable, os.path.abspath(__file__), "job", peer, lib, d, n]
                row = {"lib": lib, "d": int(d), "n": int(n)}
                try:
                    p = subprocess.run(cmd, capture_output=True, text=True, timeout=a.timeout)
                    lines = p.stdout.strip().splitlines()
                    row = json.loads(lines[-1]) if lines else dict(row, status="error",
                                                                   error=p.stderr[-300:])
                except subprocess.TimeoutExpired:
                    row["status"] = f"timeout>{a.timeout}s"
                print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()
