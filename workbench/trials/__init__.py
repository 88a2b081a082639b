"""Many runs of a play: batches of seeded trials (local or Dask), param sweeps and tuning."""
