function failures = run_tests()
%RUN_TESTS  The MATLAB/Octave front end's tests (ctest: octave_tests).
%   The CLI runs as a separate process (HEVDP_BINARY) and its files are read
%   here with Octave's own text functions; the front end's results, from
%   memory, must equal them bit for bit (the CLI writes each double's
%   shortest round-trip text, so a double read back is the same double).
%   Returns the number of failed tests.
tests = {@solve_equals_the_cli_files, @shev_solve_equals_the_cli_files, ...
         @study_equals_the_cli_files, @sweep_equals_the_cli_points, ...
         @controller_fit_and_run_equal_the_cli_files, @out_writes_the_cli_folder, @errors_name_the_field, ...
         @options_list_the_fields};
failures = 0;
for i = 1:numel(tests)
  name = func2str(tests{i});
  try
    tests{i}();
    fprintf('PASS %s\n', name);
  catch err
    failures = failures + 1;
    fprintf('FAIL %s: %s\n', name, err.message);
  end
end
fprintf('%d of %d tests failed\n', failures, numel(tests));
end

function args = coarse()
% The Python suite's cheap problem: Artemis Urban on coarse grids.
args = {'cycle', urban(), 'soc_grid', '0.5:0.002:0.7', 'alpha_grid', '0:0.25:2', 'backend', 'cpu', 'quiet', true};
end

function f = urban()
f = fullfile(getenv('HEVDP_SHARED_DATA'), 'cycles', 'artemis_urban.csv');
end

function dir = cli(varargin)
% Runs the CLI with its flags; returns its --out folder.
dir = tempname();
command = sprintf('"%s" %s -q --out "%s"', getenv('HEVDP_BINARY'), strjoin(varargin, ' '), dir);
[status, output] = system(command);
assert(status == 0, sprintf('%s: exit %d: %s', command, status, output));
end

function columns = read_csv(file)
% A CLI table as {header; column texts}, read with Octave's own functions.
lines = strsplit(fileread(file), "\n");
lines = lines(~cellfun(@isempty, lines));
header = strsplit(lines{1}, ',');
rows = cellfun(@(l) strsplit(l, ',', 'CollapseDelimiters', false), lines(2:end), 'UniformOutput', false);
assert(all(cellfun(@numel, rows) == numel(header)), [file ': ragged rows']);
body = vertcat(rows{:});
columns = struct('name', header, 'texts', num2cell(body, 1));
end

function assert_same_table(ours, file)
% Every column of the front end's table against the CLI's file: the same
% names in the same order and the same values, doubles bit for bit.
theirs = read_csv(file);
assert(isequal(fieldnames(ours)', {theirs.name}), [file ': other columns']);
for c = theirs
  mine = ours.(c.name);
  assert(numel(mine) == numel(c.texts), [c.name ': other length']);
  if isfloat(mine)
    read = str2double(c.texts(:));  % an empty field is NaN, as the CLI writes it
    assert(isequal(typecast(mine, 'uint64'), typecast(read, 'uint64')), [c.name ': other bits']);
  elseif isinteger(mine)
    assert(isequal(mine, int64(str2double(c.texts(:)))), [c.name ': other integers']);
  else
    assert(isequal(mine, c.texts(:)), [c.name ': other texts']);
  end
end
end

function x = json_numbers(file, key)
% Every number a JSON file gives `key`, in the file's order, read from its
% text (jsondecode may round the last digit).
tokens = regexp(fileread(file), ['"' key '": *([-+0-9.eE]+)'], 'tokens');
x = cellfun(@(t) str2double(t{1}), tokens);
end

function assert_same_number(ours, theirs, what)
assert(isequal(typecast(double(ours), 'uint64'), typecast(double(theirs), 'uint64')), ...
       sprintf('%s: %.17g against %.17g', what, ours, theirs));
end

function solve_equals_the_cli_files()
args = coarse();
r = hevdp.solve(args{:}, 'gear_penalty', 0.5, 'start_penalty', 2);
dir = cli('solve', '--cycle', urban(), '--soc-grid', '0.5:0.002:0.7', '--alpha-grid', '0:0.25:2', ...
          '--backend', 'cpu', '--gear-penalty', '0.5', '--start-penalty', '2');
assert_same_table(r.trajectory, fullfile(dir, 'trajectory.csv'));
assert_same_table(r.costate, fullfile(dir, 'costate.csv'));
file = fullfile(dir, 'summary.json');
for f = {'fuel_g', 'fuel_l_per_100km', 'gear_shifts_per_min', 'engine_starts_per_min', 'soc_final'}
  theirs = json_numbers(file, f{1});
  assert_same_number(r.summary.(f{1}), theirs(1), f{1});
end
summary = jsondecode(fileread(file));
assert(strcmp(r.summary.backend, summary.backend), 'backend');
end

function shev_solve_equals_the_cli_files()
% with an initial soc and an ambient temperature in place of the data's
r = hevdp.solve('model', 'shev', 'soc_grid', '0.4:0.005:0.8', 'u_grid', '0:0.05:1', 'soc_init', 0.55, ...
                'ambient_temperature', 0, 'backend', 'cpu', 'quiet', true);
dir = cli('solve', '--model', 'shev', '--soc-grid', '0.4:0.005:0.8', '--u-grid', '0:0.05:1', '--soc-init', '0.55', ...
          '--ambient-temperature', '0', '--backend', 'cpu');
assert(r.summary.soc_initial == 0.55 && r.summary.ambient_temperature_C == 0, 'conditions');
assert_same_table(r.trajectory, fullfile(dir, 'trajectory.csv'));
fuel = json_numbers(fullfile(dir, 'summary.json'), 'fuel_g');
soc = json_numbers(fullfile(dir, 'summary.json'), 'soc_final');
assert_same_number(r.summary.fuel_g, fuel(1), 'fuel_g');
assert_same_number(r.summary.soc_final, soc(1), 'soc_final');
% the DP's fuel is the sum of the trajectory's fuel per step
assert(abs(sum(r.trajectory.fuel_g) - r.summary.fuel_g) <= 1e-9 * r.summary.fuel_g, 'fuel sum');
end

function study_equals_the_cli_files()
args = coarse();
r = hevdp.study(args{:});
dir = cli('study', '--cycle', urban(), '--soc-grid', '0.5:0.002:0.7', '--alpha-grid', '0:0.25:2', '--backend', 'cpu');
names = {r.study.strategies.name};
assert(numel(names) == 4, 'four strategies');
fuel = json_numbers(fullfile(dir, 'study.json'), 'fuel_g');  % one per strategy
assert(numel(fuel) == 4, 'study.json: four fuel_g');
for i = 1:numel(names)
  assert_same_table(r.(['trajectory_' names{i}]), fullfile(dir, ['trajectory_' names{i} '.csv']));
  assert_same_table(r.(['costate_' names{i}]), fullfile(dir, ['costate_' names{i} '.csv']));
  assert_same_number(r.study.strategies(i).fuel_g, fuel(i), [names{i} ' fuel_g']);
end
end

function sweep_equals_the_cli_points()
args = coarse();
r = hevdp.sweep(args{:}, 'gear_penalty', [0 1], 'start_penalty', 3);
dir = cli('sweep', '--cycle', urban(), '--soc-grid', '0.5:0.002:0.7', '--alpha-grid', '0:0.25:2', ...
          '--backend', 'cpu', '--gear-penalty', '0', '--gear-penalty', '1', '--start-penalty', '3');
fuel = json_numbers(fullfile(dir, 'sweep.json'), 'fuel_g');
assert(numel(r.sweep.points) == 2 && numel(fuel) == 2, 'two points');
for i = 1:2
  assert_same_number(r.sweep.points(i).fuel_g, fuel(i), sprintf('point %d fuel_g', i));
end
% the penalty raises the fuel or leaves it: the fuel-optimal point is the cheapest
assert(r.sweep.points(1).fuel_g <= r.sweep.points(2).fuel_g, 'gear penalty lowered the fuel');
end

function controller_fit_and_run_equal_the_cli_files()
study = cli('study', '--cycle', urban(), '--soc-grid', '0.5:0.002:0.7', '--alpha-grid', '0:0.25:2', '--backend', 'cpu');
rules = cli('controller', 'fit', '--from', study);
mine = tempname();
fit = hevdp.controller_fit('from_dirs', study, 'out', mine);
assert(strcmp(fileread(fullfile(mine, 'rules.json')), fileread(fullfile(rules, 'rules.json'))), 'rules.json differs');
assert(numel(fit.rules.strategies) == 4, 'four strategies fitted');
file = fullfile(rules, 'rules.json');
args = coarse();
r = hevdp.controller_run(args{:}, 'rules', file, 'kind', 'a-ecms');
dir = cli('controller', 'run', '--rules', file, '--kind', 'a-ecms', '--cycle', urban(), '--soc-grid', '0.5:0.002:0.7', ...
          '--alpha-grid', '0:0.25:2', '--backend', 'cpu');
assert_same_table(r.trajectory, fullfile(dir, 'trajectory.csv'));
fuel = json_numbers(fullfile(dir, 'summary.json'), 'fuel_g');
assert_same_number(r.summary.fuel_g, fuel(1), 'fuel_g');
assert(strcmp(r.summary.controller.kind, 'a-ecms'), 'controller kind');
end

function out_writes_the_cli_folder()
args = coarse();
mine = tempname();
hevdp.solve(args{:}, 'out', mine);
dir = cli('solve', '--cycle', urban(), '--soc-grid', '0.5:0.002:0.7', '--alpha-grid', '0:0.25:2', '--backend', 'cpu');
for f = {'trajectory.csv', 'costate.csv', 'vehicle.json'}
  assert(strcmp(fileread(fullfile(mine, f{1})), fileread(fullfile(dir, f{1}))), [f{1} ' differs']);
end
end

function assert_error(id, words, varargin)
% The call fails with the MATLAB error `id` whose message holds `words`.
try
  hevdp.solve(varargin{:});
catch err
  assert(strcmp(err.identifier, id), sprintf('identifier %s, expected %s (%s)', err.identifier, id, err.message));
  assert(~isempty(strfind(err.message, words)), sprintf('"%s" does not name %s', err.message, words));
  return;
end
error('no error %s for a call naming %s', id, words);
end

function errors_name_the_field()
assert_error('hevdp:input', 'soc_grid', 'soc_grid', '0.8:0.01:0.4', 'backend', 'cpu');
assert_error('hevdp:input', 'soc_init', 'soc_init', 1.5, 'backend', 'cpu');
assert_error('hevdp:type', 'soc_init', 'soc_init', 'half');
assert_error('hevdp:type', 'soc_gird', 'soc_gird', '0.4:0.01:0.8');
assert_error('hevdp:input', 'model', 'model', 'series');
assert_error('hevdp:input', 'backend', 'backend', 'gpu');
assert_error('hevdp:input', 'no_such_cycle.csv', 'cycle', 'no_such_cycle.csv', 'backend', 'cpu');
end

function options_list_the_fields()
o = hevdp.options('solve');
names = {o.name};
assert(any(strcmp(names, 'soc_grid')) && any(strcmp(names, 'gear_penalty')), 'solve names');
o = hevdp.options('solve', 'shev');
assert(any(strcmp({o.name}, 'temperature_grid')), 'shev names');
assert(any(strcmp(hevdp.builtin_cycles(), 'artemis_urban')), 'built-in cycles');
vehicles = hevdp.builtin_vehicles();
assert(strcmp(vehicles{1}, 'p2-table1-em4hev'), 'default vehicle first');
end
