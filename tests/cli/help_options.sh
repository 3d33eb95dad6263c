#!/bin/bash
# Every option a tool accepts is in its --help, and every option --help
# lists is accepted: for each of the six tools, the options of its
# getopt_long table, as its hidden --list-options prints them (lsph-run:
# generated from the table of libcore/include/lsph/run_controls.h, like its
# --help; lsph-seed, lsph-dem2bnd, lsph-post, lsph-case, lsph-ensemble:
# from their option tables in libcore (source/seed_cli.c,
# terrain/dem2bnd_cli.c, report/post_cli.c, source/case_cli.c,
# ensemble/ensemble_cli.c; seed's and case's material options from the
# material table), like their --help), against the options named at the
# head of --help's option lines.
#
# An option line of --help starts with 2 to 8 spaces and '-' (a continuation
# line is indented further, to the text's column); its head, where the
# options are named, ends at the first two spaces in a row ("  --time S
# simulate S seconds" names --time). The Example section (from a line
# "Example..." to the next line at column 0) names other tools' options and
# is left out. --list-options itself is hidden.
set -u
B=${LSPH_BUILD:?}/tools
. "$(dirname "$0")/common.sh"

documented() { # the options --help names, one a line, sorted
  "$1" --help | awk '/^[^ ]/ { example = /^Example/ } !example' | grep -E '^ {2,8}-' | sed -E 's/^ +//; s/  .*//' | tr ' ,|' '\n\n\n' |
    grep -E '^--?[A-Za-z0-9]' | sort -u
}
accepted() {
  "$1" --list-options | grep -vx -- '--list-options' | sort -u
}

for tool in dem2bnd seed run post case ensemble; do
  exe=$B/lsph-$tool
  documented "$exe" > "$T/$tool.help" || { check "lsph-$tool --help runs" false; continue; }
  accepted "$exe" > "$T/$tool.list" || { check "lsph-$tool --list-options runs" false; continue; }
  n=$(wc -l < "$T/$tool.list")
  check "lsph-$tool --list-options prints its options ($n)" "[ $n -ge 5 ]"
  undocumented=$(comm -23 "$T/$tool.list" "$T/$tool.help" | tr '\n' ' ')
  unknown=$(comm -13 "$T/$tool.list" "$T/$tool.help" | tr '\n' ' ')
  check "lsph-$tool: every accepted option is in --help${undocumented:+ (not: $undocumented)}" \
    "[ -z '$undocumented' ]"
  check "lsph-$tool: every option in --help is accepted${unknown:+ (not: $unknown)}" \
    "[ -z '$unknown' ]"
done
exit $fail
