% Peer reference for the typed transfer functions of a FlexDyn model from its controllers' roles
% (tests/validation/linear/model_partition_test.cc, HubFlexTypeThreeMarginsAgreeWithOctave),
% computed with Octave's control package (Debian octave-control 3.4.0, SLICOT inside).
% Run from the repository root:
%   octave --no-gui --quiet tests/validation/peer/model_partition_reference.m
% Input: hub_flex_plant.mat, the plant alone (no controllers), written by
%   flexdyn-cli linearize tests/validation/linear/data/hub_flex_plant.yaml --out tests/validation/peer/hub_flex_plant.mat
% i.e. by the ordinary closed-loop linearization path, not by the plant/controller code under test.
% The controller is written here by hand from tests/validation/linear/data/hub_flex_pd.yaml:
%   torque_z = H [q_z; w_z],  H = [-0.2, -1.5] (0.1 s + 1)/(s + 1)  (direct feedthrough 0.1).
% The report's Type III (B/R_T, CR-144020 III-56) is then L = -H G with G the plant from
% load.motor.torque_z to the tip sensor's q_z, w_z; its closed loop (Type V) is feedback(L, 1).
% Output (committed) in tests/validation/peer/octave/hub_flex_typeIII_*.txt, 17 digits.
pkg load control
here = fileparts(mfilename('fullpath'));
out = fullfile(here, 'octave');
S = load(fullfile(here, 'hub_flex_plant.mat'));
inputs = cellstr(S.input_names);
outputs = cellstr(S.output_names);
iu = find(strcmp(inputs, 'load.motor.torque_z'));
iq = find(strcmp(outputs, 'sensor.tip.q_z'));
iw = find(strcmp(outputs, 'sensor.tip.w_z'));
G = ss(S.A, S.B(:, iu), S.C([iq iw], :), S.D([iq iw], iu));
s = tf('s');
H = [-0.2, -1.5] * (0.1 * s + 1) / (s + 1);
L = -(H * G);

function put(file, M)
  fid = fopen(file, 'w');
  fmt = [repmat('%.17g ', 1, columns(M)) '\n'];
  fmt = strrep(fmt, ' \n', '\n');
  fprintf(fid, fmt, M.');
  fclose(fid);
end

[gm, pm, wg, wp] = margin(L);
put(fullfile(out, 'hub_flex_typeIII_margin.txt'), [gm pm wg wp]);
[z, k] = zero(L);
z = z(:);
put(fullfile(out, 'hub_flex_typeIII_zeros.txt'), [real(z) imag(z)]);
put(fullfile(out, 'hub_flex_typeIII_gain.txt'), k);
p = eig(feedback(L, 1));
put(fullfile(out, 'hub_flex_typeIII_closed_loop_poles.txt'), [real(p) imag(p)]);
printf('gm %.17g pm %.17g wg %.17g wp %.17g\n', gm, pm, wg, wp);
