"""What the tests and the benchmarks share, and nothing shipped for users needs: a fake
OpenAI-compatible endpoint (the only stand-in the tests use: for an external LLM service)
and an independent safety monitor that checks every simulated second for conflicting greens."""
