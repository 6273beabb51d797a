% MAT-file interoperability check (Octave side), run from the repository root after
% tests/validation/peer/make_flexdyn_mat_files.sh (which writes the flexdyn_*.mat files):
%   octave-cli --quiet tests/validation/peer/mat_interop.m
% 1. loads what FlexDyn wrote and writes what Octave sees to octave/*_as_read.txt:
%    flexdyn_two_mass.mat (Level 5 compressed, `linearize --out`), flexdyn_two_mass_v73.mat
%    (`--mat-version 7.3`; Octave 7 reads v7.3 numbers, and char arrays as their codes) and
%    flexdyn_results.mat (`simulate --out r.mat`);
% 2. writes the files the MatInterop tests read: octave_written.mat (`save -v6`, uncompressed),
%    octave_written_v7.mat (`save -v7`, compressed) with the small system, names as a cell array
%    and a char matrix; octave_peer_system_v7.mat (`save -v7`) with a lightly damped 4-state
%    system (C stored as int8, D as logical) and its eigenvalues by Octave's eig() in
%    octave/peer_system_eig.txt (%.17g);
% 3. octave_nested_cells_v7.mat: a compressed cell nested 40 deep as variable A (must be refused).
% Octave 7 cannot write v7.3 (`save -v7.3` is "not yet implemented"): the v7.3 peer file comes
% from mat_interop.py (hdf5storage).
here = fileparts(mfilename('fullpath'));

function show_state_space(S, file)
  fid = fopen(file, 'w');
  fprintf(fid, 'A %s\n', mat2str(S.A, 17));
  fprintf(fid, 'B %s\n', mat2str(S.B, 17));
  fprintf(fid, 'C size %d %d\n', rows(S.C), columns(S.C));
  fprintf(fid, 'D size %d %d\n', rows(S.D), columns(S.D));
  names = {'state_names', 'input_names', 'output_names'};
  for k = 1:3
    v = S.(names{k});
    if ~ischar(v), v = char(v); end  % v7.3 char arrays load as uint16 codes in Octave 7
    fprintf(fid, '%s %s\n', names{k}, strjoin(cellstr(v)', ','));
  end
  fprintf(fid, 'class A %s\n', class(S.A));
  fclose(fid);
end

show_state_space(load(fullfile(here, 'flexdyn_two_mass.mat')), ...
                 fullfile(here, 'octave', 'flexdyn_two_mass_as_read.txt'));
show_state_space(load(fullfile(here, 'flexdyn_two_mass_v73.mat')), ...
                 fullfile(here, 'octave', 'flexdyn_two_mass_v73_as_read.txt'));

R = load(fullfile(here, 'flexdyn_results.mat'));
fid = fopen(fullfile(here, 'octave', 'flexdyn_results_as_read.txt'), 'w');
fprintf(fid, 'results size %d %d class %s\n', rows(R.results), columns(R.results), class(R.results));
fprintf(fid, 'columns class %s size %d %d\n', class(R.columns), rows(R.columns), columns(R.columns));
fprintf(fid, 'columns %s\n', strjoin(R.columns, ','));
fprintf(fid, 'column_names %s\n', strjoin(cellstr(R.column_names)', ','));
fprintf(fid, 'last row %s\n', mat2str(R.results(end, :), 17));
fclose(fid);

A = [-1 2; 0 -3]; B = [1; 0.5]; C = [1 1]; D = 0;
state_names = {'first', 'second'};
input_names = ['u'];
output_names = {'sum'};
save('-v6', fullfile(here, 'octave_written.mat'), 'A', 'B', 'C', 'D', 'state_names', 'input_names', 'output_names');
save('-v7', fullfile(here, 'octave_written_v7.mat'), 'A', 'B', 'C', 'D', 'state_names', 'input_names', 'output_names');

% two masses (2 kg, 1 kg), springs 30 and 10 N/m, stiffness-proportional damping 0.02 K
M = diag([2 1]); K = [40 -10; -10 10]; Cd = 0.02 * K;
A = [zeros(2) eye(2); -M \ K, -M \ Cd];
B = [0; 0; 0.5; 0];
C = int8([1 0 0 0; 0 1 0 0]);
D = logical([0; 0]);
state_names = char('x1', 'x2', 'x1_dot', 'x2_dot');
input_names = {'F1'};
output_names = {'x1', 'x2'};
save('-v7', fullfile(here, 'octave_peer_system_v7.mat'), 'A', 'B', 'C', 'D', 'state_names', 'input_names', 'output_names');
lambda = eig(A);
fid = fopen(fullfile(here, 'octave', 'peer_system_eig.txt'), 'w');
for k = 1:numel(lambda)
  fprintf(fid, '%.17g %.17g\n', real(lambda(k)), imag(lambda(k)));
end
fclose(fid);

A = {'deep'};
for k = 1:39
  A = {A};
end
B = 1;
save('-v7', fullfile(here, 'octave_nested_cells_v7.mat'), 'A', 'B');
printf('done\n');
