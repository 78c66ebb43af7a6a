function r = solve(varargin)
%HEVDP.SOLVE  One DP solve of a hybrid vehicle's energy management.
%   r = hevdp.solve('mission', 'artemis', 'backend', 'cpu')
%   r = hevdp.solve(NAME, VALUE, ...) solves the p2 parallel hybrid of the
%   paper (the default model) or, with 'model', 'shev', the series-hybrid
%   benchmark. The names are the request's fields, as Python's keywords and
%   the CLI's options (--soc-grid is 'soc_grid'); hevdp.options('solve')
%   lists them with their types. Grids are 'LO:STEP:HI' or [lo step hi];
%   [] leaves an optional field unset. Among them:
%     'vehicle'      a built-in vehicle's name or a vehicle JSON file
%     'cycle'        cycle names or CSV files (a cell array: back to back)
%     'mission'      a built-in mission (default 'artemis', the paper's)
%     'soc_grid', 'alpha_grid', 'soc_init', 'soc_final_min', 'soc_final_max'
%     'gear_penalty', 'start_penalty', 'reserve_penalty'   (g)
%     'backend'      'auto' (default), 'opencl', 'cpu' or 'reference'
%   The series hybrid ('model', 'shev'): 'experiment' ('base',
%   'small-battery', 'two-state'), 'soc_grid', 'temperature_grid', 'u_grid',
%   'soc_init', 'soc_final_min', 'soc_final_max', 'temperature_init',
%   'ambient_temperature', 'battery_current_limits', ...
%   Besides the fields: 'quiet' (true: no notices or progress) and 'out' (a
%   folder: the result folder the CLI's --out writes, completely or not at all).
%
%   r.summary     summary.json as a struct (fuel_g, fuel_l_per_100km, ...)
%   r.trajectory  trajectory.csv's columns as column vectors (int64 for the
%                 integer columns, cell arrays for text)
%   r.costate     costate.csv's columns (p2)
%
%   Errors are MATLAB errors with the identifier hevdp:input (a value the
%   request refuses; the message names the field), hevdp:type (a value of
%   the wrong type or an unknown name) or hevdp:error.
%   See also HEVDP.STUDY, HEVDP.SWEEP, HEVDP.TUNE, HEVDP.OPTIONS.
r = hevdp_mex('solve', varargin{:});
end
