#!/usr/bin/env bash
# hevdp solve --export-dp read back with Octave (Debian's octave; its own
# HDF5 reader, `load`, which is not h5py's): the grids against the command
# line, and one stage's cost-to-go, violation and policy against the solver's
# own arrays (dp_export_dump), bit for bit, in Octave's (Fortran) order, which
# reverses the dimensions. Run by ctest (dp_export_octave) with HEVDP_BINARY
# and DP_EXPORT_DUMP set; a missing octave-cli fails it. (Octave 7.3 prints
# "error: ignoring const execution_exception& while preparing to exit" as it
# ends, also after a pass: its exit status is what counts.)
set -euo pipefail
command -v octave-cli > /dev/null || { echo "octave-cli not found: install octave (scripts/install-deps.sh)" >&2; exit 1; }
work=$(mktemp -d /tmp/hevdp_dp_octave.XXXXXX)
trap 'rm -rf "$work"' EXIT
stage=400
args=(--mission artemis_urban --soc-grid 0.4:0.005:0.8 --alpha-grid 0:0.1:2 --backend cpu
      --gear-penalty 0.5 --start-penalty 1 -q)
"$HEVDP_BINARY" solve "${args[@]}" --export-dp "$work/dp.h5" --out "$work/out"
"$DP_EXPORT_DUMP" "$stage" "$work/stage" solve "${args[@]}" --out "$work/unused"
cat > "$work/check.m" <<'OCTAVE'
dir = getenv('WORK'); k = str2double(getenv('STAGE'));
S = load(fullfile(dir, 'dp.h5'));
bad = 0;
function bad = expect(bad, ok, what)
  if !ok, printf('FAIL: %s\n', what); bad = bad + 1; else printf('ok: %s\n', what); end
end
soc = S.states.soc(:)'; alpha = S.controls.alpha(:)';
bad = expect(bad, isequal(soc, 0.4 + (0:80) * 0.005), 'soc nodes lo + i step, 0.4:0.005:0.8');
bad = expect(bad, isequal(alpha, (0:20) * 0.1), 'alpha nodes 0:0.1:2');
n_gears = numel(S.controls.gear);
bad = expect(bad, isequal(size(S.cost_to_go)(1:3), [2 n_gears 81]), 'dimensions reversed: [engine gear soc stage]');
bad = expect(bad, strcmp(class(S.policy), 'uint8'), 'policy as uint8');
function raw = read_raw(name, type)
  f = fopen([getenv('WORK') '/stage.' name], 'r'); raw = fread(f, Inf, ['*' type]); fclose(f);
end
% Fortran order of [engine gear soc] is the engine's flat state order.
J = S.cost_to_go(:, :, :, k + 1); H = S.violation(:, :, :, k + 1); P = S.policy(:, :, :, k + 1);
bad = expect(bad, isequal(typecast(J(:), 'uint64'), typecast(read_raw('cost_to_go', 'double'), 'uint64')), ...
             'stage cost-to-go: the solver''s bits');
bad = expect(bad, isequal(typecast(H(:), 'uint64'), typecast(read_raw('violation', 'double'), 'uint64')), ...
             'stage violation: the solver''s bits');
bad = expect(bad, isequal(P(:), read_raw('policy', 'uint8')), 'stage policy: the solver''s indices');
if bad > 0, error('%d checks failed', bad); end
OCTAVE
WORK=$work STAGE=$stage octave-cli --no-gui --norc -q "$work/check.m"
