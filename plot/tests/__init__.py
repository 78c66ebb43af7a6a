"""Tests of the hevdp figure/report generator (stdlib unittest)."""
