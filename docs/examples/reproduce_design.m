% reproduce_design.m: redo what `gaingen design` did, from design.json's own plant data, with Octave's
% control package (SLICOT underneath, as MATLAB's Control System Toolbox), and compare.
%
%   octave-cli --no-gui --norc docs/examples/reproduce_design.m DESIGN_JSON [MISSION_TOML]
%
% DESIGN_JSON is the design.json that `gaingen design MISSION.toml --out DIR` wrote (a build writes the shipped
% missions' to build/<preset>/srpctl-missions/<name>/include/srpctl/gains/design.json). design.json holds the
% plant, the zero-order hold, the gains and the eigenvalues (docs/design-json.md), but not the LQR weights Q
% and R: those are read from the mission file, MISSION_TOML or else design.json's mission.file (as given to
% gaingen: relative to the current directory or to the source tree), checked against mission.sha256.
%
% Each comparison is printed with its relative difference, max|computed - design.json| / max|design.json| over
% the entries (for eigenvalues: each of design.json's paired with the nearest computed one, relative to the
% spectral radius). Exit status 0 when all are within TOL below, 1 when one is not, 2 when the files cannot
% be read.
%
% In MATLAB (R2016b or later, Control System Toolbox): move the two functions below to the end of the file
% (MATLAB wants a script's local functions last, Octave wants them before use), set
% design_file = '.../design.json' (and optionally mission_file) in the workspace and run the script.

1;  % Octave: this file is a script, not a function file

% The largest relative difference accepted. Measured with Octave 7.3 and control 3.4 on the shipped missions'
% design.json: paper at most 1.8e-13 (observer eigenvalues), leo-cubesat 3.0e-12 (the continuous LQR
% eigenvalues; its observer eigenvalues 1.0e-12, eigenvector condition 2.2e5), explicit-example 2.0e-14 (the
% discrete P); the zero-order hold 4.4e-16 or less everywhere. 1e-9 leaves more than two orders of magnitude
% for another LAPACK, Octave or MATLAB. The differences are normwise: an entry changed by delta shows as
% delta / max|entries| (a 1e-8 relative change of a gain's largest entry fails).
TOL = 1e-9;

function d = eig_difference(computed, reference)
  % Pairs each reference eigenvalue with the nearest computed one not yet used; the largest distance
  % relative to the reference's spectral radius.
  d = 0;
  left = computed(:);
  for k = 1:numel(reference)
    [dist, at] = min(abs(left - reference(k)));
    d = max(d, dist);
    left(at) = [];
  end
  d = d / max(max(abs(reference)), realmin);
end

function M = toml_matrix(section, key, n)
  % Q or R of the mission's [controller]: a list of numbers (the diagonal) or a list of rows
  % (docs/mission-format.md); identity when absent. Enough TOML for these two keys, not a TOML parser.
  text = regexprep(section, '#[^\n]*', '');  % comments
  at = regexp(text, ['(^|\n)\s*' key '\s*=\s*\['], 'end', 'once');
  if isempty(at)
    M = eye(n);
    return;
  end
  depth = 1;
  stop = at;
  while depth > 0
    stop = stop + 1;
    depth = depth + (text(stop) == '[') - (text(stop) == ']');
  end
  body = strrep(text(at + 1:stop - 1), '_', '');
  rows = regexp(body, '\[([^\]]*)\]', 'tokens');
  if isempty(rows)
    M = diag(str2num(['[' body ']']));  %#ok<ST2NM>
  else
    M = cell2mat(cellfun(@(r) str2num(['[' r{1} ']']), rows(:), 'UniformOutput', false));  %#ok<ST2NM>
  end
end

if exist('OCTAVE_VERSION', 'builtin')
  pkg load control
  args = argv();
  if numel(args) < 1 || numel(args) > 2
    fprintf(2, 'usage: octave-cli --no-gui --norc reproduce_design.m DESIGN_JSON [MISSION_TOML]\n');
    exit(2);
  end
  design_file = args{1};
  if numel(args) == 2
    mission_file = args{2};
  end
end

% --- design.json: matrices (arrays of rows) decode to matrices, eigenvalues ([re, im] pairs) to n x 2 ---
if ~exist(design_file, 'file')
  fprintf(2, 'reproduce_design: no file %s\n', design_file);
  exit(2);
end
d = jsondecode(fileread(design_file));       % MATLAB: jsondecode (R2016b)
cplx = @(pairs) complex(pairs(:, 1), pairs(:, 2));
A = d.plant.A;  B = d.plant.B;  C = d.plant.C;  G = d.plant.G;
T = d.discrete.sample_time;
[n, m] = size(B);

% --- the mission's LQR weights ---
if ~exist('mission_file', 'var')
  source_dir = fullfile(fileparts(mfilename('fullpath')), '..', '..');
  mission_file = d.mission.file;
  if ~exist(mission_file, 'file')
    mission_file = fullfile(source_dir, d.mission.file);
  end
end
if ~exist(mission_file, 'file')
  fprintf(2, 'reproduce_design: no mission file %s (design.json mission.file); give it as the second argument\n', ...
          mission_file);
  exit(2);
end
mission_text = fileread(mission_file);
if exist('OCTAVE_VERSION', 'builtin') && ~strcmp(hash('sha256', mission_text), d.mission.sha256)
  fprintf(2, 'reproduce_design: %s is not the mission designed (sha256 differs from design.json mission.sha256)\n', ...
          mission_file);
  exit(2);
end
section = regexp(mission_text, '(^|\n)\[controller\][^\n]*\n(.*?)(\n\[|$)', 'tokens', 'once');
Q = toml_matrix(section{2}, 'Q', n);
R = toml_matrix(section{2}, 'R', m);

fprintf('%s: mission %s (%s), %d states, %d inputs, T = %g s, controller %s, observer %s\n', design_file, ...
        d.mission.name, mission_file, n, m, T, d.controller.design, d.observer.design);
checks = {};  % {what, relative difference}

% --- zero-order hold: MATLAB c2d(ss(A,[B G],C,0), T, 'zoh'); python-control sys.sample(T, 'zoh') ---
plant = ss(A, [B G], C, zeros(size(C, 1), m + size(G, 2)));
discrete = c2d(plant, T, 'zoh');
Ad = discrete.a;  Bd = discrete.b(:, 1:m);  Gd = discrete.b(:, m + 1:end);
rel = @(X, Y) max(abs(X(:) - Y(:))) / max(max(abs(Y(:))), realmin);
checks(end + 1, :) = {'c2d zoh          discrete.A', rel(Ad, d.discrete.A)};
checks(end + 1, :) = {'c2d zoh          discrete.B', rel(Bd, d.discrete.B)};
checks(end + 1, :) = {'c2d zoh          discrete.G', rel(Gd, d.discrete.G)};

% --- continuous LQR: MATLAB [K,P,e] = lqr(A,B,Q,R); python-control control.lqr(A,B,Q,R) ---
[Kc, Pc, ec] = lqr(A, B, Q, R);
checks(end + 1, :) = {'lqr              lqr.continuous.K', rel(Kc, d.lqr.continuous.K)};
checks(end + 1, :) = {'lqr              lqr.continuous.P', rel(Pc, d.lqr.continuous.P)};
checks(end + 1, :) = {'lqr eig(A-BK)    lqr.continuous.eigenvalues', eig_difference(ec, cplx(d.lqr.continuous.eigenvalues))};

% --- discrete LQR on (Ad, Bd): MATLAB [K,P,e] = dlqr(Ad,Bd,Q,R); python-control control.dlqr(Ad,Bd,Q,R) ---
% (dlqr, not lqrd: the weights are those of the discrete sum, docs/design.md 2.3)
[Kd, Pd, ed] = dlqr(Ad, Bd, Q, R);
checks(end + 1, :) = {'dlqr             lqr.discrete.K', rel(Kd, d.lqr.discrete.K)};
checks(end + 1, :) = {'dlqr             lqr.discrete.P', rel(Pd, d.lqr.discrete.P)};
checks(end + 1, :) = {'dlqr eig(Ad-BdK) lqr.discrete.eigenvalues', eig_difference(ed, cplx(d.lqr.discrete.eigenvalues))};
if strcmp(d.controller.design, 'lqr')
  checks(end + 1, :) = {'dlqr             controller.K (the gain flown)', rel(Kd, d.controller.K)};
end

% --- the closed loop of the gain flown (lqr, place or hinf): MATLAB eig(Ad - Bd*K), damp(ss(Ad-Bd*K,[],[],[],T)) ---
K = d.controller.K;
checks(end + 1, :) = {'eig(Ad-Bd*K)     controller.eigenvalues', eig_difference(eig(Ad - Bd * K), cplx(d.controller.eigenvalues))};

% --- the observer's error dynamics. Current form (MATLAB's estim(...,'current'), or kalman(...,'current')
% for the Kalman design): x_pred = Phi x_est + Gamma u, x_est = x_pred + L (y - Cz x_pred), so the error
% obeys e(k+1) = (Phi - L Cz Phi) e(k). Phi and Cz may be augmented with the disturbance states. ---
if ~strcmp(d.observer.form, 'current')
  fprintf(2, 'reproduce_design: observer.form "%s": only "current" is known here\n', d.observer.form);
  exit(2);
end
Phi = d.observer.A;  Cz = d.observer.C;  L = d.observer.L;
checks(end + 1, :) = {'eig(Phi-L*Cz*Phi) observer.eigenvalues', eig_difference(eig(Phi - L * Cz * Phi), cplx(d.observer.eigenvalues))};
% The plant block of the observer model is the zero-order hold itself.
checks(end + 1, :) = {'c2d zoh          observer.A(1:n,1:n)', rel(Ad, Phi(1:n, 1:n))};

failed = 0;
for k = 1:size(checks, 1)
  ok = checks{k, 2} <= TOL;
  failed = failed + ~ok;
  marks = {'FAIL', 'ok'};
  fprintf('  %-4s %-48s relative difference %.2e\n', marks{ok + 1}, checks{k, 1}, checks{k, 2});
end
if failed
  fprintf('%d of %d comparisons exceed the tolerance %.0e\n', failed, size(checks, 1), TOL);
  exit(1);
end
fprintf('all %d comparisons within %.0e\n', size(checks, 1), TOL);
