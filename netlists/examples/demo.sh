#!/bin/sh
# make demo: the point of mvlsim in a few seconds, on the paper's Figure 1 network and system (10),
# a tri-state bus circuit run over tacts into a VCD, and one adequacy experiment.
set -e
MVLSIM=${1:-build/bin/mvlsim}
EX=$(dirname "$0")/paper
say() { printf '\n\033[1m== %s\033[0m\n' "$*"; }

say "Figure 1 of the paper: 8 binary equations with feedback, inputs x9 x10 x11 ($EX/fig1.mvl)"
grep -v '^#' "$EX/fig1.mvl" | grep -v '^$'

say "Structure: which nodes follow from the inputs, which form the cyclic core, where to cut it"
"$MVLSIM" analyze "$EX/fig1.mvl"

say "All solutions for x9=x10=x11=1, through the cut (Theorem 2): the paper lists three"
"$MVLSIM" solutions "$EX/fig1.mvl" --set x9=1,x10=1,x11=1

say "Where iteration goes from two starts: simple (Jacobi) iteration oscillates, Seidel converges"
for init in first x4=1,x6=1; do
  for method in simple seidel ranked; do
    printf -- '-- %-6s from %-9s ' "$method" "$init:"
    "$MVLSIM" solve "$EX/fig1.mvl" --set x9=1,x10=1,x11=1 --method "$method" --init "$init" \
      2>&1 | grep -E '^(values|error)' | head -n 1 || true
  done
done

say "From all 256 starts (Theorem 4): simple iteration fails from some, Seidel converges from all"
"$MVLSIM" stategraph "$EX/fig1.mvl" --set x9=1,x10=1,x11=1 --method seidel

say "System (10): x1 = XNOR(x1,x2), x2 = NAND(x1,x2). Its state graph under simple iteration"
"$MVLSIM" stategraph "$EX/system10.mvl"

Y=$(dirname "$0")/yosys
OUT=$(dirname "$(dirname "$MVLSIM")")/demo
mkdir -p "$OUT"

say "A sequential circuit with a tri-state bus, run over tacts ($Y/bus_counters.v)"
cat <<'TEXT'
Two 4-bit counters share one 4-bit bus through tri-state drivers: counter a drives it when
sel[0] = 1, counter b when sel[1] = 1 (a counts up every tact, b counts down while it drives;
rst loads a = 0, b = 9). A register 'seen' keeps the last value driven onto the bus. Yosys
synthesized the Verilog into bus_counters.json; every net is 0/1/x/z. One stimulus line per
tact (clk rst sel[1] sel[0]); mvlsim solves each tact, samples the outputs and clocks:
TEXT
"$MVLSIM" run "$Y/bus_counters.json" --stimulus "$Y/bus_counters.stim" \
  --vcd "$OUT/bus_counters.vcd" > "$OUT/bus_counters.out"
grep -v '^#' "$Y/bus_counters.stim" | paste -d ' ' - "$OUT/bus_counters.out" | awk '{
  sel = substr($1, 3, 2); bus = substr($3, 1, 4)
  if (sel == "00") note = "  nobody drives: z"
  else if (sel == "01") note = "  a drives"
  else if (sel == "10") note = "  b drives"
  else if (bus ~ /x/) note = "  BOTH drive and differ: contention, x"
  else note = "  both drive, and agree"
  if (substr($1, 2, 1) == "1") note = note "; rst at the clock"
  printf "  tact %2s  rst=%s sel=%s  bus=%s  seen=%s%s\n", $2, substr($1, 2, 1), sel,
         bus, substr($3, 5, 4), note
}'
cat <<TEXT
b starts at x (it has no initial value), so the bus is x in tact 0. In tacts 5 and 7 both
counters drive different values: the bits on which they agree stay, the others are x (a short
circuit, shown, not hidden), and 'seen' takes the x one tact later.
The waveform of every input, node, register and driver (bus[0]#1 is a's driver, bus[0]#2 b's)
is in $OUT/bus_counters.vcd; open it with
  gtkwave $OUT/bus_counters.vcd
(add --vcd-steps to see the iteration steps inside each tact).
TEXT

say "The same in the REPL: a breakpoint on bus[0]=x stops at tact 0 (b not reset yet) and tact 5"
printf 'break bus[0]=x\nrun 2\nrun\nprint bus[3] bus[2] bus[1] bus[0]\n' |
  "$MVLSIM" repl "$Y/bus_counters.json" --stimulus "$Y/bus_counters.stim"

say "A digital model of an analog system: the altitude channel W_h, trapezoidal companion form"
"$MVLSIM" adequacy sine --system wh --realization companion --scheme trap --policy seidel \
  --wkv 300 --x 50
echo "(the paper's delA = 0.386, dfi = 19.2 deg: the model's sine is 38.6 % too large, 19.2 deg late)"

printf '\nEvery subcommand takes --json; README.md has a tutorial and the keys. The tests: make test\n'
