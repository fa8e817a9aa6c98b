#!/bin/sh
# Plays gaitforge-server's port-0 contract for the gaitforge-trial tests. FAKE_MODE selects how
# it behaves; its pid goes to $FAKE_PIDS, its arguments to $FAKE_SERVER_ARGS.
echo $$ >> "$FAKE_PIDS"
echo "$@" > "$FAKE_SERVER_ARGS"
case "$FAKE_SERVER_MODE" in
  die) exit 4 ;;
  garbage) echo "hello there"; exec sleep 600 ;;
  silent) exec sleep 600 ;;
  stubborn) trap '' TERM; echo "listening agent=3100 monitor=3200"; exec sleep 600 ;;
  *) echo "listening agent=3100 monitor=3200"; exec sleep 600 ;;
esac
