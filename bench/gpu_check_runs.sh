#!/usr/bin/env bash
# The solves bench/gpu_check.sh times on the GPU and compares byte for byte
# with the cpu backend's (bench/gpu_check_prepare.sh): a name, then the
# arguments of `hevdp solve`, one per line. Built-in data only (the paper's
# Artemis mission, the series hybrid's data): the shared data does not travel.
echo "p2_paper --soc-grid 0.4:0.001:0.8 --alpha-grid 0:0.05:2"
echo "p2_fine --soc-grid 0.4:0.0001:0.8 --alpha-grid 0:0.01:2"
echo "shev_base --model shev --experiment base"
echo "shev_two_state --model shev --experiment two-state"
