% Bode phase references for tests/validation/linear/bode_phase_test.cc, computed with Octave's
% control package (Debian octave 7.3.0, octave-control 3.4.0). Run from the repository root:
%   octave --no-gui --quiet tests/validation/peer/bode_phase_reference.m
% Writes the systems to tests/validation/linear/data/bode_*_{A,B,C,D}.txt (the --ss format) and,
% computed from the files as read back, [mag, pha] = bode(sys, w) to
% tests/validation/peer/octave/bode_*_bode.txt: rows "w mag_dB phase_deg", 17 significant digits.
%
% Octave's bode phase is unwrap(arg(H)) * 180/pi (control-3.4.0/bode.m): the principal value of the
% first sample, then unwrapped from sample to sample. It is evaluated on a dense grid
% (logspace(-3, 3, 6001), 1000 points a decade, so that no lightly damped resonance moves the
% phase by more than a few degrees between two samples and unwrap follows it) and every 20th
% point (50 a decade, 301 points) is written.
pkg load control
root = fileparts(fileparts(fileparts(fileparts(mfilename('fullpath')))));
data = fullfile(root, 'tests', 'validation', 'linear', 'data');
out = fullfile(root, 'tests', 'validation', 'peer', 'octave');

function put(file, M, comment)
  fid = fopen(file, 'w');
  if nargin > 2, fprintf(fid, '# %s\n', comment); end
  fmt = [repmat('%.17g ', 1, columns(M)) '\n'];
  fmt = strrep(fmt, ' \n', '\n');
  fprintf(fid, fmt, M.');
  fclose(fid);
end

function M = read_matrix(prefix, letter)
  M = load('-ascii', [prefix '_' letter '.txt']);
end

% Series connection: u -> s1 -> s2 (y = y2).
function [A, B, C, D] = series2(A1, B1, C1, D1, A2, B2, C2, D2)
  n1 = rows(A1); n2 = rows(A2);
  A = [A1, zeros(n1, n2); B2 * C1, A2];
  B = [B1; B2 * D1];
  C = [D2 * C1, C2];
  D = D2 * D1;
end

% Second-order section (b2 s^2 + b1 s + b0) / (s^2 + a1 s + a0), controllable canonical form.
function [A, B, C, D] = section(b2, b1, b0, a1, a0)
  A = [0 1; -a0 -a1];
  B = [0; 1];
  C = [b0 - b2 * a0, b1 - b2 * a1];
  D = b2;
end

% The 40-state plant: 20 sections with poles w_k = 0.3 (50/0.3)^(k/19), zeta 0.02, k = 0..19;
% sections 0..3 have a right-half-plane zero pair at 1.3 w_k (zeta_z = -0.1), sections 4..7 a
% left-half-plane pair at 0.8 w_k (zeta_z = 0.05), the other 12 are w_k^2/(s^2 + 2 zeta w_k s + w_k^2).
% Every section has DC gain 1, so k_B = 1. rigid = true replaces section 8 by 1/s^2 (N = 2).
function [A, B, C, D] = plant40(rigid)
  A = zeros(0, 0); B = zeros(0, 1); C = zeros(1, 0); D = 1;
  for k = 0:19
    wp = 0.3 * (50 / 0.3)^(k / 19);
    a1 = 2 * 0.02 * wp; a0 = wp^2;
    if k < 4
      wz = 1.3 * wp; g = a0 / wz^2;
      [As, Bs, Cs, Ds] = section(g, -g * 2 * 0.1 * wz, g * wz^2, a1, a0);
    elseif k < 8
      wz = 0.8 * wp; g = a0 / wz^2;
      [As, Bs, Cs, Ds] = section(g, g * 2 * 0.05 * wz, g * wz^2, a1, a0);
    elseif k == 8 && rigid
      [As, Bs, Cs, Ds] = section(0, 0, 1, 0, 0);
    else
      [As, Bs, Cs, Ds] = section(0, 0, a0, a1, a0);
    end
    [A, B, C, D] = series2(A, B, C, D, As, Bs, Cs, Ds);
  end
end

systems = {};
% label, A, B, C, D, description
systems(end + 1, :) = {'bode_nmp3', [0 1 0; 0 0 1; -1 -3 -3], [0; 0; 1], [2 -3 1], 0, ...
                       '(s - 1)(s - 2)/(s + 1)^3, controllable canonical form; k_B = 2'};
systems(end + 1, :) = {'bode_integrator', 0, 1, 1, 0, '1/s'};
systems(end + 1, :) = {'bode_int2_lead', [0 1; 0 0], [0; 1], [1 1], 0, '(s + 1)/s^2'};
systems(end + 1, :) = {'bode_int2_lag', [0 1 0; 0 0 1; 0 0 -1], [0; 0; 1], [1 0 0], 0, '1/(s^2 (s + 1))'};
systems(end + 1, :) = {'bode_negative_dc', -1, 1, -1, 0, '-1/(s + 1)'};
systems(end + 1, :) = {'bode_undamped', [0 1 0; -1.522756 0 1; 0 0 -1], [0; 0; 1], [1 0 0], 0, ...
                       '1/((s^2 + 1.234^2)(s + 1)): an undamped pole pair at 1.234 rad/s'};
systems(end + 1, :) = {'bode_light', [0 1 0; -1.522756 -2.468e-4 1; 0 0 -1], [0; 0; 1], [1 0 0], 0, ...
                       '1/((s^2 + 2e-4 1.234 s + 1.234^2)(s + 1)): the same pair with zeta = 1e-4'};
[A, B, C, D] = plant40(false);
systems(end + 1, :) = {'bode_nmp40', A, B, C, D, ...
                       '40 states: 20 lightly damped pole pairs, 4 RHP and 4 LHP zero pairs, k_B = 1'};
[A, B, C, D] = plant40(true);
systems(end + 1, :) = {'bode_nmp40_rigid', A, B, C, D, ...
                       '40 states: bode_nmp40 with section 8 replaced by 1/s^2 (N = 2)'};

w_dense = logspace(-3, 3, 6001)';
keep = 1:20:rows(w_dense);
for i = 1:rows(systems)
  [label, A, B, C, D, what] = systems{i, :};
  prefix = fullfile(data, label);
  comment = [what '; written by tests/validation/peer/bode_phase_reference.m'];
  put([prefix '_A.txt'], A, comment);
  put([prefix '_B.txt'], B, comment);
  put([prefix '_C.txt'], C, comment);
  put([prefix '_D.txt'], D, comment);
  sys = ss(read_matrix(prefix, 'A'), read_matrix(prefix, 'B'), read_matrix(prefix, 'C'), ...
           read_matrix(prefix, 'D'));
  [mag, pha] = bode(sys, w_dense);
  put(fullfile(out, [label '_bode.txt']), [w_dense(keep) 20 * log10(mag(keep)) pha(keep)]);
end
printf('wrote %d systems\n', rows(systems));
