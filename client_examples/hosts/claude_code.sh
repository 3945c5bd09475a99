#!/usr/bin/env bash
# Register the LA-Light server with Claude Code (run from the repository root after the
# README's install). Claude Code starts it over stdio when a session needs it.
set -euo pipefail
claude mcp add lalight -- "$(pwd)/.venv/bin/lalight" serve --network four_way --scenario emv --seed 1
