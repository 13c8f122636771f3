% The design `gaingen design` does for missions/paper.toml with controller.design = "hinf", in Octave with
% octave-control (SLICOT inside), for the whole-process comparison of compare-octave.sh:
%   zero-order hold (c2d), LQR (lqr) and discrete LQR (dlqr), the current-form observer with two constant
%   disturbance states by pole placement (place on the dual pair), and H-infinity state feedback: gamma_min
%   by bisection to 1e-6 relative as gaingen (tests/reference/control/hinf_gamma_min.m: care/dare with the
%   indefinite weight diag(R, -gamma^2 I)) in continuous and discrete time, and the gains at 1.1 gamma_min.
%   octave-cli --no-gui bench/gaingen/paper_design.m
pkg load control
here = fileparts(mfilename('fullpath'));
addpath(fullfile(here, '..', '..', 'tests', 'reference', 'control'));  % hinf_feasible.m, hinf_gamma_min.m
mu = 3.986004418e14;
r0 = norm([4292.87e3; 8924.17e3]);
w2 = mu / r0^3;
A = [zeros(2) eye(2); w2 * eye(2) zeros(2)];
B = [zeros(2); eye(2)];
G = B;
C = [eye(2) zeros(2)];
Q = eye(4); R = eye(2); T = 0.1; backoff = 1.1;
obs_poles = [-2.0, -2.1, -2.2, -2.3, -2.4, -2.5];

sys = c2d(ss(A, [B G], C, zeros(2, 4)), T, 'zoh');
Ad = sys.a; Bd = sys.b(:, 1:2); Gd = sys.b(:, 3:4);
[Kc, Pc] = lqr(A, B, Q, R);
[Kd, Pd] = dlqr(Ad, Bd, Q, R);
Phi = [Ad Gd; zeros(2, 4) eye(2)];
Cz = [C zeros(2)];
L = place(Phi', (Cz * Phi)', exp(obs_poles * T))';

warning('off', 'all');  % dare warns of singular matrices at infeasible gammas
gc = hinf_gamma_min(false, A, B, G, Q, R, 1e-6);
[Xh, ~, Kh] = care(A, [B G], Q, blkdiag(R, -(backoff * gc)^2 * eye(2)));
gd = hinf_gamma_min(true, Ad, Bd, Gd, Q, R, 1e-6);
[Xhd, ~, Khd] = dare(Ad, [Bd Gd], Q, blkdiag(R, -(backoff * gc)^2 * eye(2)));
printf('gamma_min continuous %.10g discrete %.10g\n', gc, gd);
printf('K discrete (hinf) %s\n', mat2str(Khd(1:2, :), 10));
