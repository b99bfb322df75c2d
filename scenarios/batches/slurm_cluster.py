# scenarios/batches/slurm_cluster.py: keep it running while batches use the cluster
from dask_jobqueue import SLURMCluster

cluster = SLURMCluster(
    queue="normal",
    account="myproject",
    cores=1,
    processes=1,
    memory="4GB",
    walltime="02:00:00",
    job_script_prologue=["source /path/to/drivermodel/.venv/bin/activate"],
    scheduler_options={"host": "0.0.0.0", "port": 8786},
)
cluster.adapt(minimum_jobs=0, maximum_jobs=64)  # or cluster.scale(jobs=32)
print("scheduler:", cluster.scheduler_address)
input("Enter stops the cluster\n")
