# bench/common/goal.sh — the goal line every benchmark prints last (bench/README.md "Goal
# lines"), which bench/all collects into its summary table. Source it from a bench's run script:
#
#   goal_line BENCHMARK FIGURE BASELINE RATIO GOAL VERDICT
#     prints "GOAL<TAB>BENCHMARK<TAB>FIGURE<TAB>BASELINE<TAB>RATIO<TAB>GOAL<TAB>VERDICT"; VERDICT is
#     ok, MISS, or "-" when GOAL is "no goal set".
#   goal_verdict VALUE OP LIMIT
#     prints ok when VALUE OP LIMIT holds (OP one of < <= > >=), else MISS.
#   goal_ratio A B
#     prints A / B with two decimals and "×" ("-" when B is 0).

goal_line() { printf 'GOAL\t%s\t%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4" "$5" "$6"; }

goal_verdict() {
  awk -v v="$1" -v op="$2" -v l="$3" 'BEGIN {
    ok = (op == "<") ? v < l : (op == "<=") ? v <= l : (op == ">") ? v > l : (op == ">=") ? v >= l : 0
    print (ok ? "ok" : "MISS") }'
}

goal_ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b + 0 == 0) print "-"; else printf "%.2f×\n", a / b }'; }
