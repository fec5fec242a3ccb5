# The altitude channel W_h(p) of a cruise missile (spec adequacy.md, seed eq. 5) as a product of
# links, in order FROM THE INPUT. Each line: link n0 n1 [n2] / d0 d1 [d2] (ascending powers of p).
# T_i = 5, T_B = 4.4, T_B1 = 0.360, tau_B1 = 0.046, T_pv = 0.1, tau_B = 0.061, eta_B = 0.344,
# tau_k = 0.0422, eta_k = 0.086, tau_B2 = 0.175, xi_B2 = 0.416 (seconds).
name wh
link 1 5 / 1 4.4                                  # (T_i p + 1)/(T_B p + 1)
link 1 / 1 0.36                                   # 1/(T_B1 p + 1)
link 1 / 1 0.046                                  # 1/(tau_B1 p + 1)
link 1 0.1 / 1 0.041968 0.003721                  # (T_pv p + 1)/(tau_B^2 p^2 + 2 eta_B tau_B p + 1)
link 1 -0.0072584 -0.00178084 / 1 0.1456 0.030625 # (-tau_k^2 p^2 - 2 eta_k tau_k p + 1)/(tau_B2^2 p^2 + 2 xi_B2 tau_B2 p + 1)
