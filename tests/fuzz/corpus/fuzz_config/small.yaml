rbpf:
  particles: 30
  matcher:
    kernel_size: 1
backend:
  solver:
    robust_loss: cauchy
limits:
  max_threads: 4
