"""MCP server exposing the LA-Light toolkit over a SUMO simulation."""
