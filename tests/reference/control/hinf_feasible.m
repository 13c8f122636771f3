% [ok, X, K] = hinf_feasible(discrete, A, B, G, Q, R, gamma): is gamma attainable by H-infinity state feedback
% for x' = A x + B u + G w (x+ = ... if discrete), z = [Q^1/2 x; R^1/2 u]? By Octave's care/dare (SLICOT
% SB02OD) with the indefinite weight diag(R, -gamma^2 I) on [B, G] (B [R 0; 0 -gamma^2 I]^-1 B' =
% B R^-1 B' - gamma^-2 G G', the game Riccati equation of gaingen/control/include/srpctl/control/hinf.hpp).
% Feasible: a solution, X >= 0 (min eig >= -1e-10 max |eig|), the game closed loop and A - B K (K the
% first m rows of the gain) stable, and (discrete) gamma^2 I - G' X G > 0. Shared by hinf_reference.m
% and bench/gaingen/paper_design.m.
function [ok, X, K] = hinf_feasible(discrete, A, B, G, Q, R, g)
  ok = false; X = []; K = [];
  m = columns(B); q = columns(G);
  Bt = [B, G]; Rt = blkdiag(R, -g^2 * eye(q));
  % SB02OD occasionally fails to reorder its Schur form at a feasible gamma ("roundoff changed values
  % of some complex eigenvalues", seen on leo-cubesat discrete in a narrow band around 1004.8); such a
  % fluke would derail the bisection, so a failed solve is retried on the same problem in other
  % orthonormal coordinates x = U x~ (feasibility and X = U X~ U' do not depend on them).
  solved = false;
  n = rows(A);
  [U, ~] = qr(reshape(sin(1:n^2), n, n));
  for attempt = 1:2
    if attempt == 1, T = eye(n); else, T = U; end
    try
      if discrete
        [Xt, l, Kt] = dare(T' * A * T, T' * Bt, T' * Q * T, Rt);
      else
        [Xt, l, Kt] = care(T' * A * T, T' * Bt, T' * Q * T, Rt);
      end
      X = T * Xt * T'; Kt = Kt * T';
      solved = true;
      break;
    catch
    end
  end
  if ~solved, return; end
  X = (X + X') / 2;
  e = eig(X);
  if min(e) < -1e-10 * max(abs(e)), return; end
  K = Kt(1:m, :);
  if discrete
    if any(abs(l) >= 1) || any(abs(eig(A - B * K)) >= 1), return; end
    if min(eig(g^2 * eye(q) - G' * X * G)) <= 0, return; end
  else
    if any(real(l) >= 0) || any(real(eig(A - B * K)) >= 0), return; end
  end
  ok = true;
end
