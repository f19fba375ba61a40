#!/usr/bin/env bash
# Where a steering step spends its time, per method: `perf record` of `sandbox bench` on one
# scene, self time grouped by the part of the step each function belongs to (docs/performance.md).
#   sandbox/bench/profile_breakdown.sh BUILD_DIR [AGENTS] [SCENE] [METHODS] [STEPS]
# Needs linux-perf. Setup (CTMAT builds, tables, loading) is excluded by its symbols and the
# remainder is reported as shares of the step.
set -euo pipefail
build=${1:?usage: profile_breakdown.sh BUILD_DIR [AGENTS] [SCENE] [METHODS] [STEPS]}
agents=${2:-1000} scene=${3:-lattice} methods=${4:-orca,ervo,matrvo,matrvo-pre}
steps=${5:-$((200000 / agents + 20))}
command -v perf >/dev/null || { echo "profile_breakdown: apt-get install linux-perf" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-11s %6s %8s %8s %8s %8s %8s %8s %8s %8s\n' method agents grid lines lp fallback heading frame live other
IFS=, read -ra list <<<"$methods"
for m in "${list[@]}"; do
  perf record -q -o "$tmp/perf.data" "$build/bin/sandbox" bench --scenes "$scene" --tuples 1 \
    --horizon-backoff 0 --methods "$m" --agents "$agents" --steps "$steps" >/dev/null 2>&1
  perf report -i "$tmp/perf.data" --no-children --stdio --sort symbol 2>/dev/null |
    awk -v m="$m" -v n="$agents" '
      /^ +[0-9.]+%/ {
        p = $1; sub("%", "", p); sym = $0; sub(/^.*\] /, "", sym)
        # Setup: shape models, tables, the loader, page faults in the kernel.
        if ($0 ~ /\[k\]/ || sym ~ /tuple_min_radius|tuple_signed_distance|tuple_area|optimise_cover|CGAL|__gmp|build_ctmat|ctmat_cover|_dl_|do_lookup|MinkowskiTable::build|MinkowskiTable::add_shape|ErvoTable::ErvoTable|min_enclosing/) next
        if (sym ~ /NeighbourGrid|choose_neighbours/) c = "grid"
        else if (sym ~ /linear_program|solve_velocity/) c = "lp"
        else if (sym ~ /sidestep|shorter_horizon/) c = "fallback"
        else if (sym ~ /heading|fit|turn|swept|width/) c = "heading"
        else if (sym ~ /place|fill_frame|lay_out|state_of|Impl::compute|integrate|sincos/) c = "frame"
        else if (sym ~ /[Ll]iveness|goal_velocity|preferred/) c = "live"
        else if (sym ~ /vo_nearest|_pair_vo|PairVos|neighbour_slot|_lines|half_plane|can_meet|minkowski|difference|lookup|cone|ellipse|ervo|Ervo|hull|merge|solve_agent|step_lines/) c = "lines"
        else c = "other"
        s[c] += p; t += p
      }
      END {
        printf "%-11s %6d", m, n
        split("grid lines lp fallback heading frame live other", k, " ")
        for (i = 1; i <= 8; ++i) printf " %7.1f%%", (t > 0 ? 100 * s[k[i]] / t : 0)
        printf "\n"
      }'
done
