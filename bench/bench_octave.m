% SPDX-License-Identifier: GPL-3.0-or-later
% The published script's equations through GNU Octave's ode45 at
% rtol = atol = 1e-8 over 0.3 s, timed for `lp bench reduced`:
%   octave --no-gui --quiet bench/bench_octave.m RUNS
% prints "BENCH <microseconds per run> <rhs evaluations>".
1;
% The published MATLAB script's equations (report section 2.6.1 / appendix)
% in our own Octave transcription, the one definition of them: the test
% reference tests/fixtures/paper_code_octave.m loads it from here (with
% script_rhs_only set, so that the timing below does not run), which keeps
% that reference on Octave's solver and this transcription, never on the
% harness's C code. A change here changes the reference: make it only with
% the published script in hand, then regenerate the fixture.
function dY = script_rhs(t, Y, Ms, m, Mu_d, g, lambda, rr, L, omega, M)
  theta = Y(1); dtheta = Y(2); y = Y(3); dy = Y(4);
  l = L + y - rr*(3.14159 + theta);
  dl_dt = dy - rr*dtheta;
  d2theta = (-3/(2*l)) * g * sin(theta) * ((Ms + 2*m)/(Ms + 3*m)) - (2/l) * dtheta * dl_dt;
  E = exp(Mu_d*(pi + theta));
  d2y = (Mu_d*m*g*cos(theta)*E + Mu_d*m*l*omega^2*E - Mu_d*M*g) / ...
        (M*Mu_d + lambda*rr*E - lambda*rr + m*Mu_d*E);
  dY = [dtheta; d2theta; dy; d2y];
end
if exist('script_rhs_only', 'var') == 1
  return;
end

% The published script's values, the evaluations counted.
function dY = counted_rhs(t, Y)
  global nfev
  nfev = nfev + 1;
  Ms = 0.0004; m = 0.0039; Mu_d = 0.257; g = 9.80665; lambda = 0.00059;
  rr = 0.0003; L = 0.5; omega = 1.5; M = 0.030732;
  dY = script_rhs(t, Y, Ms, m, Mu_d, g, lambda, rr, L, omega, M);
end

global nfev
args = argv();
runs = 10;
if numel(args) >= 1
  runs = str2double(args{1});
end
opts = odeset('RelTol', 1e-8, 'AbsTol', 1e-8);
nfev = 0;
[t, X] = ode45(@counted_rhs, [0 0.3], [1.57079632679; 0; 0; 0], opts);
evals = nfev;
times = zeros(1, 3);
for k = 1:3
  t0 = tic;
  for r = 1:runs
    [tt, XX] = ode45(@counted_rhs, [0 0.3], [1.57079632679; 0; 0; 0], opts);  % no output args would plot
  end
  times(k) = toc(t0) / runs * 1e6;
end
printf('final heavy_y %.9f\n', X(end, 3));
printf('BENCH %.3f %d\n', median(times), evals);
