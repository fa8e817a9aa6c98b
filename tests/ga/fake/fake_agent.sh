#!/bin/sh
# Plays gaitforge-agent for the gaitforge-trial tests: writes a fitness file where --fitness-out
# says, or misbehaves as FAKE_AGENT_MODE says. Pid to $FAKE_PIDS, arguments to $FAKE_AGENT_ARGS.
echo $$ >> "$FAKE_PIDS"
echo "$@" > "$FAKE_AGENT_ARGS"
fitness=""
while [ $# -gt 0 ]; do
  if [ "$1" = "--fitness-out" ]; then fitness="$2"; fi
  shift
done
case "$FAKE_AGENT_MODE" in
  fail) echo "fake agent: no body" >&2; exit 2 ;;
  hang) exec sleep 600 ;;
  nofile) exit 0 ;;
  *) echo "fitness = 1.25" > "$fitness" ;;
esac
