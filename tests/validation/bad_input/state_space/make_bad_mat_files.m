% Writes the Octave-made bad state-space MAT-files of state_space_bad_input_test.cc; run from
% the repository root: octave-cli --quiet tests/validation/bad_input/state_space/make_bad_mat_files.m
% (the other files here are the issue-13 reproducers, copied from shared/reproducers/state-space/)
here = fileparts(mfilename('fullpath'));
B = [0; 1]; C = [1 0]; D = 0;
A = sparse([0 1; -4 -0.4]);
save('-v7', fullfile(here, 'sparse_A.mat'), 'A', 'B', 'C', 'D');
A = [0 1; -4 -0.4] + 1i * eye(2);
save('-v7', fullfile(here, 'complex_A.mat'), 'A', 'B', 'C', 'D');
A = struct('value', [0 1; -4 -0.4]);
save('-v7', fullfile(here, 'struct_A.mat'), 'A', 'B', 'C', 'D');
A = [0 1; -4 -0.4];
state_names = {1, 2};
save('-v7', fullfile(here, 'names_cell_of_numbers.mat'), 'A', 'B', 'C', 'D', 'state_names');
state_names = {{'x1'}, {'x2'}};
save('-v7', fullfile(here, 'names_cell_of_cells.mat'), 'A', 'B', 'C', 'D', 'state_names');
B = [0; 1; 2];
save('-v6', fullfile(here, 'B_three_rows.mat'), 'A', 'B', 'C', 'D');
B = [0; 1]; D = [0 0];
save('-v7', fullfile(here, 'D_wrong_size.mat'), 'A', 'B', 'C', 'D');
A = ones(2, 2, 2); D = 0;
save('-v7', fullfile(here, 'A_three_dims.mat'), 'A', 'B', 'C', 'D');
A = 'not numbers';
save('-v7', fullfile(here, 'A_char.mat'), 'A', 'B');
A = [0 1 2; -4 -0.4 3];
save('-v7', fullfile(here, 'A_not_square.mat'), 'A', 'B');
A = [0 1; -4 -0.4]; state_names = {'only_one'};
save('-v7', fullfile(here, 'names_count.mat'), 'A', 'B', 'C', 'D', 'state_names');
printf('done\n');
