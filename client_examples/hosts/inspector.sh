#!/usr/bin/env bash
# The MCP Inspector's CLI mode against `lalight serve` (run from the repository root after the
# README's install; needs Node.js and npm). Lists the tools, then reads one junction's layout.
set -euo pipefail
server=("$(pwd)/.venv/bin/lalight" serve --network four_way)
npx -y @modelcontextprotocol/inspector --cli "${server[@]}" --method tools/list
npx -y @modelcontextprotocol/inspector --cli "${server[@]}" --method tools/call \
  --tool-name get_intersection_layout --tool-arg junction_id=J
