#!/bin/sh
# A peer planner that writes a plan claiming success whose robots jump two cells in one step.
# usage: write_invalid.sh OUT
cp "$(dirname "$0")/../bench/tiny-invalid.txt" "$1"
