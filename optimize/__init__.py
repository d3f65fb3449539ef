"""CMA-ES tuning of the 66 nervous-system parameters (paper Sect. 2.4) on top of the cpgwalk core.

Modules, one job each:

* :mod:`optimize.settings` -- the tuning-config schema (``configs/tune.yaml``) and its strict loader
* :mod:`optimize.space` -- parameter names, groups, bounds, and the encoding to CMA's normalised vector
* :mod:`optimize.objective` -- the named, weighted cost terms and the (pure) evaluation of one parameter set
* :mod:`optimize.executors` -- serial / process-pool / dask evaluation with retries of failed workers
* :mod:`optimize.runner` -- the pycma ask/tell loop, checkpoint, logs and resume
* :mod:`optimize.records` -- the run folder's files, written atomically
* :mod:`optimize.plot` -- the convergence plot
* :mod:`optimize.calibrate` -- phase-reset calibration (paper App. A.2)
* :mod:`optimize.cli` -- ``cpgwalk tune`` and ``cpgwalk calibrate-reset`` (``register(subparsers)``)

Importing this package imports neither cma nor the simulator; workers never import cma.
"""
