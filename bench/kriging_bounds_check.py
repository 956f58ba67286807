#!/usr/bin/python3
"""Is a test-RMSE gap to scikit-learn the fit or the hyperparameter bounds?

    bench/kriging_bounds_check.py PEER --d 3 --n 2000 --pantopt-json FIT.json

FIT.json is bench_kriging's output on PEER/data/d{d}_train_n{n}.csv (its "hyper" object: the
length-scales in raw units and sigma2). Fits scikit-learn's GaussianProcessRegressor on the same
files twice, set up as PEER/kriging_bench.py (Matern-5/2, normalize_y, alpha 1e-10, one start):
1. with the kernel fixed at pantopt's hyperparameters (no optimisation);
2. optimised with pantopt's length-scale bounds (0.01 to 10 x range, where the peer script has
   0.01 to 2 x range) and the amplitude up to 1e5 instead of 1e3 (pantopt concentrates sigma2
   out and bounds it not at all).
Prints one JSON line each: test RMSE, log-likelihood (original output units, as the peer script
reports it), length-scales and the normalised amplitude. When both give pantopt's RMSE, the gap
comes from the optimum the likelihood picks inside wider bounds, not from pantopt's numerics.
Needs Debian's python3-sklearn; about 2 minutes at n = 2000.
"""
import argparse
import json

import numpy as np
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import ConstantKernel, Matern


def load(path):
    a = np.loadtxt(path, delimiter=",", skiprows=1)
    return a[:, :-1], a[:, -1]


def report(case, gp, xt, yt, y):
    mu = gp.predict(xt)
    params = gp.kernel_.get_params()
    print(json.dumps({
        "case": case,
        "rmse": float(np.sqrt(np.mean((mu - yt) ** 2))),
        "log_likelihood": float(gp.log_marginal_likelihood_value_ - len(y) * np.log(np.std(y))),
        "length_scales": [float(v) for v in np.atleast_1d(params["k2__length_scale"])],
        "amplitude2_normalised": float(params["k1__constant_value"])}), flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("peer")
    ap.add_argument("--d", type=int, required=True)
    ap.add_argument("--n", type=int, required=True)
    ap.add_argument("--pantopt-json", required=True)
    a = ap.parse_args()
    x, y = load(f"{a.peer}/data/d{a.d}_train_n{a.n}.csv")
    xt, yt = load(f"{a.peer}/data/d{a.d}_test.csv")
    with open(a.pantopt_json) as f:
        hyper = json.load(f)["hyper"]
    length_scales = [hyper[f"length_scale[x{k + 1}]"] for k in range(a.d)]
    sd = np.std(y)
    span = x.max(0) - x.min(0)
    fixed = ConstantKernel(hyper["sigma2"] / sd ** 2, "fixed") * Matern(length_scales, "fixed",
                                                                         nu=2.5)
    report("sklearn at pantopt's hyperparameters",
           GaussianProcessRegressor(fixed, alpha=1e-10, normalize_y=True, optimizer=None)
           .fit(x, y), xt, yt, y)
    wide = ConstantKernel(1.0, (1e-3, 1e5)) * Matern(0.5 * span, [(0.01 * r, 10 * r) for r in span],
                                                     nu=2.5)
    report("sklearn optimised with pantopt's bounds",
           GaussianProcessRegressor(wide, alpha=1e-10, normalize_y=True, n_restarts_optimizer=0)
           .fit(x, y), xt, yt, y)


if __name__ == "__main__":
    main()
