"""Replays of recorded episodes: record a trace, draw its frames, write GIF/MP4 (needs the ``viz`` extra)."""
