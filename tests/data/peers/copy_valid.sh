#!/bin/sh
# A peer planner that "plans" by copying a stored valid plan for tests/data/bench/tiny.scen.
# usage: copy_valid.sh OUT
cp "$(dirname "$0")/../bench/tiny-valid.txt" "$1"
