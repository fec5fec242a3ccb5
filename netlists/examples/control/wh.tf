# The altitude channel W_h(p) of a cruise missile (spec adequacy.md, seed eq. 5), as
# W(p) = C(p)/D(p). Coefficients by ascending powers of p: c0 c1 ... cm and d0 d1 ... dn.
# D is monic (d7 = 1) as the seed prints it; the digits are the expansion of wh_links.tf.
name wh
c 120434.58589084308 613342.2256450695 55544.589986510204 -1530.9023115980774 -107.2373639689245
d 120434.58589084308 601398.29419776553 330577.0829126102 73140.259297156823 11501.891467729145 817.70144357895106 40.777155178708995 1
