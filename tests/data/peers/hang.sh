#!/bin/sh
# A peer planner that never answers; the harness must kill it (and its sleep) at the timeout.
# usage: hang.sh OUT
sleep 300
echo never > "$1"
