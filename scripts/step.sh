#!/usr/bin/env bash
# One step of `make run` / `make test`, told so that a newcomer can follow the first run:
#   step.sh N/TOTAL "what" "how long it usually takes" COMMAND...
# prints "[N/TOTAL] what (usually ...)" before, the elapsed time after, and for build steps
# (what starts with "build") how many compilations the compiler cache served.
set -uo pipefail
pos=$1 what=$2 usual=$3; shift 3
start=$(date +%s)
printf '\n\033[1m[%s] %s\033[0m  (usually %s)\n' "$pos" "$what" "$usual"
cache_report=0
if [[ $what == build* ]] && command -v ccache >/dev/null; then
  cache_report=1
  ccache --zero-stats >/dev/null 2>&1 || true
fi
"$@"; rc=$?
secs=$(( $(date +%s) - start ))
took=$(printf '%dm%02ds' $((secs / 60)) $((secs % 60)))
if [ $cache_report -eq 1 ]; then
  stats=$(ccache --print-stats 2>/dev/null)
  hit=$(awk -F'\t' '$1 == "direct_cache_hit" || $1 == "preprocessed_cache_hit" {s += $2} END {print s + 0}' <<<"$stats")
  miss=$(awk -F'\t' '$1 == "cache_miss" {print $2 + 0}' <<<"$stats")
  [ -n "$miss" ] && took="$took; compiler cache: $hit of $((hit + miss)) compilations served"
fi
if [ $rc -eq 0 ]; then
  printf '\033[1m[%s] done in %s\033[0m\n' "$pos" "$took"
else
  printf '\033[1m[%s] FAILED after %s (exit %d)\033[0m\n' "$pos" "$took" "$rc"
fi
exit $rc
