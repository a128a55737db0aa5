#!/bin/sh
# Runs a command and prints how many lines of its output match a pattern, then its exit status,
# for ctest cases that count a report (PASS_REGULAR_EXPRESSION ignores the exit code):
#   count_lines.sh PATTERN COMMAND [ARGS...]
pattern=$1
shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out" | grep -c -- "$pattern"
echo "exit status $rc"
