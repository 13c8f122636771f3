% The paper mission's closed loops in Octave, for the whole-process comparison with `hostsim run`
% (bench/hostsim/run_bench.py): the linear paper model integrated sample to sample by ode45 at the
% mission's tolerances with the command held; the discrete designs computed here with octave-control
% (ZOH by expm, dlqr) and gaingen's observer gains L from PARAMS (multi-input placement is not unique); methods open-loop, lqr,
% observer, observer-lqr, observer-lqr-dob. Prints the metrics (paper eqs. 23-25) as JSON.
% Usage: octave-cli closed_loops_octave.m PARAMS.json
pkg load control
args = argv();
p = jsondecode(fileread(args{1}));
A = p.A; B = p.B; C = p.C; G = p.G; Q = diag(p.Q); R = diag(p.R);
T = p.sample_time; N = p.samples; x0 = p.x0(:); w = p.w(:); poles = p.observer_poles(:);
n = rows(A); m = columns(B); q = columns(G); ny = rows(C);
M = zeros(n + m + q); M(1:n, 1:n) = A; M(1:n, n+1:n+m) = B; M(1:n, n+m+1:end) = G;
E = expm(M * T);
Ad = E(1:n, 1:n); Bd = E(1:n, n+1:n+m); Gd = E(1:n, n+m+1:end);
K = dlqr(Ad, Bd, Q, R);
plain.phi = Ad; plain.gamma = Bd; plain.c = C; plain.L = p.L_plain; plain.k = K; plain.init = pinv(C);
phi = [Ad, Gd; zeros(q, n), eye(q)]; cz = [C, zeros(ny, q)];
dob.phi = phi; dob.gamma = [Bd; zeros(q, m)]; dob.c = cz; dob.L = p.L_dob;  % poles checked by the scipy script
dob.k = [K, pinv(Bd) * Gd]; dob.init = [pinv(C); zeros(q, ny)];
opts = odeset('RelTol', p.rtol, 'AbsTol', p.atol);
methods = p.methods;
out = struct();
for i = 1:numel(methods)
  method = methods{i};
  x = x0; z = []; u_prev = zeros(m, 1); err = zeros(N + 1, 1); energy = 0;
  for k = 0:N
    t = k * T;
    if strcmp(method, 'open-loop')
      u = zeros(m, 1);
    elseif strcmp(method, 'lqr')
      u = -K * x;
    else
      if strcmp(method, 'observer-lqr-dob') tab = dob; else tab = plain; end
      y = C * x;
      if isempty(z)
        z = tab.init * y;
      else
        zbar = tab.phi * z + tab.gamma * u_prev;
        z = zbar + tab.L * (y - tab.c * zbar);
      end
      if strcmp(method, 'observer') u = zeros(m, 1); else u = -tab.k * z; end
    end
    err(k + 1) = norm(C * x);
    if k == N break; end
    energy = energy + (u' * u) * T;
    forcing = B * u + G * w;
    [~, xs] = ode45(@(tt, xx) A * xx + forcing, [t, t + T], x, opts);
    x = xs(end, :)'; u_prev = u;
  end
  tail = err(end - max(1, floor((N + 1) / 10)) + 1:end);
  rms = sqrt(sum(0.5 * T * (err(2:end).^2 + err(1:end-1).^2)) / (N * T));
  out.(strrep(method, '-', '_')) = struct('terminal_error_m', err(end), 'rms_error_m', rms, ...
                                          'control_energy', energy, 'steady_state_error_m', max(tail));
end
disp(jsonencode(out));
