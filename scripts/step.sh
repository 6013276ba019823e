#!/usr/bin/env bash
# One step of `make run` / `make test`, told so that a newcomer can follow the first run:
#   step.sh N/TOTAL "what" "how long it usually takes" COMMAND...
# prints "[N/TOTAL] what (usually ...)" before, the elapsed time after, and for build steps
# (what starts with "build") how many compilations the compiler cache served.
set -uo pipefail
pos=$1 what=$2 usual=$3; shift 3
start=$(date +%s)
bold='' plain=''
if [ -t 1 ]; then bold=$'\033[1m' plain=$'\033[0m'; fi
printf '\n%s[%s] %s%s  (usually %s)\n' "$bold" "$pos" "$what" "$plain" "$usual"
# counts HIT MISS of ccache's statistics (the difference before/after is this step's).
counts() {
  ccache --print-stats 2>/dev/null | awk -F'\t' '
    $1 == "direct_cache_hit" || $1 == "preprocessed_cache_hit" {h += $2}
    $1 == "cache_miss" {m += $2} END {print h + 0, m + 0}'
}
cache_report=0
if [[ $what == build* ]] && command -v ccache >/dev/null; then
  cache_report=1
  read -r hit0 miss0 < <(counts)
fi
"$@"; rc=$?
secs=$(( $(date +%s) - start ))
took=$(printf '%dm%02ds' $((secs / 60)) $((secs % 60)))
if [ $cache_report -eq 1 ]; then
  read -r hit1 miss1 < <(counts)
  hit=$((hit1 - hit0)) miss=$((miss1 - miss0))
  took="$took; compiler cache: $hit of $((hit + miss)) compilations served"
fi
if [ $rc -eq 0 ]; then
  printf '%s[%s] done in %s%s\n' "$bold" "$pos" "$took" "$plain"
else
  printf '%s[%s] FAILED after %s (exit %d)%s\n' "$bold" "$pos" "$took" "$rc" "$plain"
fi
exit $rc
