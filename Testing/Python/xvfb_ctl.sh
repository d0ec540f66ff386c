#!/bin/bash
# Start or stop an Xvfb server for the rendering tests (a ctest fixture).
#   xvfb_ctl.sh start DISPLAY_NUMBER PIDFILE  -- returns once the server answers
#   xvfb_ctl.sh stop  DISPLAY_NUMBER PIDFILE  -- returns once the server has exited
set -u
action=$1 display=$2 pidfile=$3
case "$action" in
  start)
    if [ -f "$pidfile" ] && kill -0 "$(cat "$pidfile")" 2>/dev/null; then
      kill "$(cat "$pidfile")" 2>/dev/null; sleep 1
    fi
    rm -f "/tmp/.X${display}-lock" "/tmp/.X11-unix/X${display}"
    # -noreset: by default Xvfb resets when its last client leaves, and a client connecting
    # during the reset fails ("bad X server connection").
    Xvfb ":${display}" -screen 0 1280x900x24 -nolisten tcp -noreset >/dev/null 2>&1 &
    echo $! > "$pidfile"
    for _ in $(seq 1 100); do
      if xdpyinfo -display ":${display}" >/dev/null 2>&1; then exit 0; fi
      sleep 0.1
    done
    echo "Xvfb :${display} did not answer" >&2
    exit 1
    ;;
  stop)
    if [ -f "$pidfile" ]; then
      pid=$(cat "$pidfile")
      kill "$pid" 2>/dev/null
      for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      rm -f "$pidfile"
    fi
    exit 0
    ;;
esac
exit 2
