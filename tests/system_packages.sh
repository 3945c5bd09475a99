#!/usr/bin/env bash
# The distribution's packages the tests use besides Python's: Chromium (the live view in a
# real browser) and Xvfb with xauth (sumo-gui on a virtual display), and pkill. Installed only
# when absent.
set -euo pipefail
missing=()
command -v chromium >/dev/null || missing+=(chromium)
command -v Xvfb >/dev/null || missing+=(xvfb)
command -v xvfb-run >/dev/null || missing+=(xvfb)
command -v xauth >/dev/null || missing+=(xauth)  # xvfb-run needs it; only recommended by xvfb
command -v pkill >/dev/null || missing+=(procps)  # tests/gui_session.py closes a window
if ((${#missing[@]})); then
    if [[ $(id -u) -ne 0 ]]; then
        echo "the tests need: ${missing[*]}; install them as root (apt-get install ${missing[*]})" >&2
        exit 1
    fi
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
        "${missing[@]}" >/dev/null
fi
