#!/bin/sh
# Runs a command and prints its exit status last, for ctest cases that match their output with
# PASS_REGULAR_EXPRESSION (which ignores the exit code): the pattern ends in "exit status 0" for a run
# that must succeed, "exit status [1-9]" for an input that must be refused.
"$@" 2>&1
echo "exit status $?"
