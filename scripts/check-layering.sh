#!/usr/bin/env bash
# Checks that every #include "X/..." in engine/D/ names D itself or a domain D depends on, directly
# or through others, by the graph of engine/CMakeLists.txt (its ew_engine_domain(D DEPS...) lines).
# A quoted include of anything else under engine/ or of ui/, web/, headless/ is a violation too,
# and so is a folder of engine/ that is not a domain. Run by ctest (engine_layering); prints every
# violation as file:line and exits 1 if there is one.
#
# usage: scripts/check-layering.sh [SOURCE_DIR]   (default: the repository of this script)
set -euo pipefail
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
engine="$root/engine"

declare -A deps
while read -r name rest; do
  deps[$name]="$rest"
done < <(sed -nE 's/^ew_engine_domain\(([a-z_]+)([ a-z_]*)\).*/\1 \2/p' "$engine/CMakeLists.txt")
if [ ${#deps[@]} -eq 0 ]; then
  echo "check-layering: no ew_engine_domain(...) lines in $engine/CMakeLists.txt" >&2
  exit 2
fi

# Everything domain $1 may include: itself and the transitive closure of its dependencies.
visible() {
  local todo="$1" seen=" " d
  while [ -n "${todo// /}" ]; do
    read -r d todo <<<"$todo"
    case "$seen" in *" $d "*) continue ;; esac
    seen+="$d "
    todo+=" ${deps[$d]:-}"
  done
  echo "$seen"
}

status=0
for dir in "$engine"/*/; do
  domain="$(basename "$dir")"
  if [ -z "${deps[$domain]+set}" ]; then
    echo "engine/$domain/: a folder of engine/ that is not a domain (no ew_engine_domain($domain ...) in engine/CMakeLists.txt)"
    status=1
    continue
  fi
  allowed="$(visible "$domain")"
  while IFS=: read -r file line text; do
    [[ $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\"([^\"/]+)/ ]] || continue
    target="${BASH_REMATCH[1]}"
    if [ -z "${deps[$target]+set}" ] && [ ! -d "$engine/$target" ] &&
       [ "$target" != ui ] && [ "$target" != web ] && [ "$target" != headless ]; then
      continue  # a library's own folder, e.g. "csdp/..."
    fi
    case "$allowed" in
      *" $target "*) ;;
      *)
        echo "${file#"$root"/}:$line: engine/$domain includes $target/, which it does not depend on" \
             "(engine/$domain sees:$allowed)"
        status=1
        ;;
    esac
  done < <(grep -nHE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$dir"*.h "$dir"*.cc 2>/dev/null || true)
done
if [ $status -eq 0 ]; then
  echo "check-layering: every #include of engine/ follows the graph of engine/CMakeLists.txt"
fi
exit $status
