% g = hinf_gamma_min(discrete, A, B, G, Q, R, tol): the smallest feasible gamma (hinf_feasible) to relative
% tolerance tol. Bracket: from gamma = 1 double until feasible, halve until infeasible; then bisect
% geometrically until hi / lo <= 1 + tol; returns hi (feasible).
function g = hinf_gamma_min(discrete, A, B, G, Q, R, tol)
  hi = 1;
  while ~hinf_feasible(discrete, A, B, G, Q, R, hi), hi = 2 * hi; end
  lo = hi / 2;
  while hinf_feasible(discrete, A, B, G, Q, R, lo), hi = lo; lo = lo / 2; end
  while hi / lo > 1 + tol
    mid = sqrt(lo * hi);
    if hinf_feasible(discrete, A, B, G, Q, R, mid), hi = mid; else, lo = mid; end
  end
  g = hi;
end
