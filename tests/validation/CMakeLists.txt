# Physics checks (seconds to a minute each): run scenes and compare against analytic values.
file(GLOB SPH_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS SPH_VALIDATION_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sph_io GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()

# Each validation case file at a coarse spacing (seconds), measured by scripts/accuracy/measure.py
# against its analytic solution or reference data. Tolerances, and why:
function(sph_accuracy_test name case checks)
  add_test(NAME accuracy_${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/accuracy_case.sh $<TARGET_FILE:sph>
                   ${PROJECT_SOURCE_DIR} ${case} "${checks}" ${ARGN})
  set_tests_properties(accuracy_${name} PROPERTIES LABELS validation TIMEOUT 300
                       ENVIRONMENT OMP_WAIT_POLICY=passive)
endfunction()

# L/20 (measured 2.6% and 2.8% worst over the tabulated times; 1.6% and 1.0% at L/40). 4% keeps
# a margin over round-off and platform differences; without the wall's own stress the wall drags
# with half the shear and the profile is off by far more.
sph_accuracy_test(poiseuille poiseuille "l2_worst<=0.04 series_vs_table<=1e-5"
  --set numerics.spacing=5e-5 --set fluid.0.min=[0.0,2.5e-5] --set fluid.0.max=[0.5e-3,0.975e-3])
sph_accuracy_test(couette couette "l2_worst<=0.04"
  --set numerics.spacing=5e-5 --set fluid.0.min=[0.0,2.5e-5] --set fluid.0.max=[0.5e-3,0.975e-3])
# Start-up Poiseuille flow of an Oldroyd-B fluid (Waters & King; cases/oldroyd_b_poiseuille.toml as
# shipped, 2h/40) to t = 2.5 s, through the overshoot: measured at the check times t = 1, 2, 2.2 s
# 2.1% worst velocity-profile L2 and 7.0% polymer shear stress L2 against the series. 3% and 10%
# leave room for round-off; the solvent alone (no polymer) is 12.7% off at t = 1 s, and the
# numerics before the background pressure (cubic spline, h = 1.3 dx) break up: 16.6% at t = 2 s.
sph_accuracy_test(oldroyd_b_poiseuille oldroyd_b_poiseuille "l2_worst_check_times<=0.03 tau_l2_worst_check_times<=0.10"
  --set time.end=2.5)
# The Oldroyd-B drop at Wi = 1 (cases/drop_impact_oldroydb.toml at D/50, half its spacing) to T = 6
# against its VOF reference, on the drop's main body (measure.py body_width): measured peak W/D 2.46
# (11% wide of 2.21) and a recoil to 1.76, 29% below the peak (the reference's 28%). Not the
# issue's floors (5% at D/100; bench/results/oldroyd_b.md): a guard that the elastic recoil is
# there (a Newtonian drop draws back 0%) and the body does not run away (the solvent alone spreads
# to 5.4 D); 15% and a depth of 15% leave room for the coarse lattice's scatter.
sph_accuracy_test(drop_impact_oldroydb drop_impact_oldroydb "body_peak_error<=0.15 body_recoil_depth>=0.15"
  --set numerics.spacing=4e-4 --set time.end=0.12)
# The Oldroyd-B drop at Wi = 0.01 against the Newtonian drop of the same total viscosity (the
# tolerance and why: in the script).
add_test(NAME oldroyd_b_drop_limit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/oldroyd_b_drop_limit.sh
         $<TARGET_FILE:sph> ${PROJECT_SOURCE_DIR})
set_tests_properties(oldroyd_b_drop_limit PROPERTIES LABELS validation TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive)
# Steady Poiseuille flow with a Navier slip length L/10 (cases/poiseuille_slip.toml), L/20: measured
# 0.99% L2 against F/(2 nu) (y (L - y) + lambda L) (1.06% with lambda = L/50). The same run without
# the slip pass is 35% off it (and the slipping profile 53% off the no-slip parabola), so 3% fails
# a slip that is lost or mis-scaled.
sph_accuracy_test(poiseuille_slip poiseuille_slip "l2_steady<=0.03"
  --set numerics.spacing=5e-5 --set fluid.0.min=[0.0,2.5e-5] --set fluid.0.max=[0.5e-3,0.975e-3])
# H/10: pressure L2 1.6% below the top two layers, Linf 2.8%: particle-scale pressure noise (the
# mean over depth bands is within 0.5% of rho g depth); 2.5% and 5% allow for it. No fluid
# particle may be outside the tank in any frame.
sph_accuracy_test(hydrostatic hydrostatic "pressure_l2<=0.025 pressure_linf<=0.05 particles_crossing_wall<=0"
  --set numerics.spacing=0.01 --set fluid.0.min=[0.005,0.005] --set fluid.0.max=[0.195,0.105])
# With delta-SPH density diffusion (delta = 0.1) the noise goes: 0.56% L2, 0.54% Linf at H/10
# (0.71% at H/40); 1% is issue 3's floor, which the plain scheme misses (above).
sph_accuracy_test(hydrostatic_diffusion hydrostatic "pressure_l2<=0.01 pressure_linf<=0.02 particles_crossing_wall<=0"
  --set physics.density_diffusion=0.1
  --set numerics.spacing=0.01 --set fluid.0.min=[0.005,0.005] --set fluid.0.max=[0.195,0.105])
# a/20 to T = 3: 6.7% RMS against Martin & Moyce (their two column sizes differ by about 5%
# from each other; SPH without a gate runs a little ahead). 15% catches a front that is wrong.
sph_accuracy_test(dam_break dam_break "front_rms_martin_moyce<=0.15 front_rms_koshizuka_oka<=0.15"
  --set numerics.spacing=0.005 --set fluid.0.min=[0.0025,0.0025] --set fluid.0.max=[0.0975,0.1975])
# R/20 at the case's h/dx = 1.6: both semi-axes within 0.2% of the ODE, area (sum m/rho) within
# 0.13%. 2% is the issue's floor; at h/dx = 1.3 the compressed semi-axis is 6% long and fails.
sph_accuracy_test(elliptical_drop elliptical_drop "a_error<=0.02 b_error<=0.02 area_change<=0.005"
  --set numerics.spacing=0.05)
# Laplace pressure of a static disc (cases/laplace_disc.toml as shipped, R/20, the continuum surface
# force of engine/passes/surface_*.hpp): measured +1.9% (the surface particles' curvature 1.019/R;
# bench/results/surface_tension.md), the issue's 2% floor. 3% fails the model without its depth
# correction (+4.7%), with the plain divergence of n or at h = 1.3 dx (16-19% high) and without the
# force (p = 0); the spread of p over the averaged frames (0.14%) must stay below 2% (settled).
sph_accuracy_test(laplace_disc laplace_disc "laplace_error<=0.03 pressure_spread<=0.02")
# Square to circle (cases/square_to_circle.toml as shipped, about R/20, to t = 10 eta R / sigma):
# measured the surface particles' radius std / mean 0.47% at the end (the square starts at 11%, a
# lattice disc's own is 1.5%) and the inner pressure +4.5% of sigma/R (the curvature 2.1% high, and p
# 2.4% above sigma kappa: not yet the static disc). A force too weak to round the square in the run
# leaves the std near 11%, a missing one p = 0; 1% (2 x the measured) and 6% (the model without the
# depth correction: +7.4%) fail those with room for round-off.
sph_accuracy_test(square_to_circle square_to_circle "radius_std_end<=0.01 laplace_error<=0.06")
# Oscillating drop (cases/oscillating_drop.toml at R/10, 4 periods, with its particle shifting): measured
# period 7.7% long of Lamb's (the curvature's depth correction takes the parallel surface's excess out of
# the mode-2 curvature and leaves the estimator's own low response; without the shifting the inner
# particles pair up and the health monitor stops the run), decay 0.95 of the Laplacian viscous form's
# (that form gives half the physical rate), fit residual 1.9% of the amplitude
# (bench/results/surface_tension.md). A surface force twice or half sigma's (the theory follows the
# case's sigma) puts the period 29% / 41% off, a missing one leaves no oscillation; an undamped or
# growing mode fails the decay's lower bound, noise swamping the mode the residual (the stress-tensor
# form at R/10: decay 3.8, residual 24%, both fail). 12%, 0.3-1.5 and 8% leave room for how the fits
# move with the noise (the decay ratio went 0.75 / 0.57 / 0.95 over the changes of this stop).
sph_accuracy_test(oscillating_drop oscillating_drop
  "period_error<=0.12 decay_over_laplacian_form>=0.3 decay_over_laplacian_form<=1.5 fit_residual<=0.08"
  --set numerics.spacing=1e-4)
# The Laplace disc at R/10 with the pairwise cohesion (kernels/cohesion.hpp; c0 = 15 m/s keeps its bulk
# tension's compression under 1%): a regression band about the model's own error in its mechanical
# pressure (-24%, bench/results/surface_tension.md), which the force 15% stronger or weaker leaves (-18%, -34%)
# and no force too; 0.5 dx flags clumps.
sph_accuracy_test(laplace_disc_cohesion laplace_disc
  "laplace_mechanical_signed_error>=-0.28 laplace_mechanical_signed_error<=-0.20 min_pair_over_dx>=0.5"
  --set numerics.spacing=1e-4 --set physics.sound_speed=15.0 --set physics.surface_tension_model=\"cohesion\")
# Static contact angle (cases/sessile_drop.toml at R/10, passes/contact_angle.hpp, on its wall with a
# slip length R): measured at t = 40 ms, height-base and circle-fit angles, 60 degrees set: 75.8 / 68.3;
# 120 set: 111.8 / 111.9; 90 set: 97.0 / 92.6. The same on a no-slip wall, where the contact line stays
# nearly pinned: 81.6 / 73.3 and 98.2 / 102.6. Not the issue's 5 degrees (bench/results/surface_tension.md,
# Contact-line slip): a guard that the pass turns the drop the right way and that the wall slips, each bound
# half-way between the slipping and the no-slip angle.
sph_accuracy_test(sessile_drop_60 sessile_drop "angle_height_base<=78.7 angle_circle_fit<=70.8"
  --set numerics.spacing=1e-4 --set boundary.contact_angle=60)
sph_accuracy_test(sessile_drop_120 sessile_drop "angle_height_base>=105 angle_circle_fit>=107.2"
  --set numerics.spacing=1e-4 --set boundary.contact_angle=120)
# Steady Poiseuille flow between the Laplacian (Morris) viscosity's walls (cases/poiseuille_slip.toml,
# L/20, physics.viscous_form = "laplacian", wall_velocity.hpp): no-slip, measured 0.14% L2 against the
# parabola (12.6% when the wall particles too carried the mirror velocity, which put the wall dx/2 inside
# the fluid): 1% fails that; with the slip length L/10, 2.5% against F/(2 nu) (y (L - y) + lambda L) (the
# no-slip profile is 50% off it): 4%.
sph_accuracy_test(poiseuille_laplacian poiseuille_slip "l2_steady<=0.01"
  --set numerics.spacing=5e-5 --set fluid.0.min=[0.0,2.5e-5] --set fluid.0.max=[0.5e-3,0.975e-3]
  --set physics.viscous_form=\"laplacian\" --set boundary.slip_length=0)
sph_accuracy_test(poiseuille_slip_laplacian poiseuille_slip "l2_steady<=0.04"
  --set numerics.spacing=5e-5 --set fluid.0.min=[0.0,2.5e-5] --set fluid.0.max=[0.5e-3,0.975e-3]
  --set physics.viscous_form=\"laplacian\")
# Taylor-Green vortex, L/25, with the transport-velocity formulation (and the Morris viscosity, Wendland
# C2 at h/dx = 2, a 1% jittered start: the option row of bench/accuracy). Measured: max-speed decay
# 4.1% off exp(-8 pi^2 t/Re) at t = 1, L1 velocity error 0.076 (t = 0.5) and 0.056 (t = 1). The same
# settings with the transport velocity off: 17% and L1 0.28 / 0.24 (the lattice breaks up at the
# stagnation points); a background-pressure term of the wrong sign: see accuracy_notes.md. 6% and
# 0.08-0.10 leave room for round-off while failing either.
sph_accuracy_test(taylor_green_transport taylor_green
  "max_speed_decay_error_t1.0<=0.06 l1_velocity_t0.5<=0.10 l1_velocity_t1.0<=0.08"
  --set numerics.spacing=0.04 --set numerics.transport_velocity=true
  --set physics.viscous_form=\"laplacian\" --set numerics.kernel=\"wendland_c2\"
  --set numerics.smoothing_ratio=2.0 --set fluid.0.position_jitter=0.01)
# Viscous gravity current (Huppert 1982), H0/10 to t = 1 s (the block 4 x 1 cm, 400 particles, 2.6 s):
# against the lubrication PDE from the same block. Measured: RMS half-width sigma +8.2%, front +14.8%
# at t = 1 s (the coarse SPH runs ahead: +5.1% / +9.1% at H0/40, bench/results/accuracy_notes.md).
# The checks are windows about the measured coarse values, not the physics floor: their job is to
# catch a broken wall or viscous term in either direction. Measured breaks: the wall's own stress
# off (tau_w = 0) gives sigma +31%, front +35%; the viscosity doubled in the run (reference at the
# case's) sigma -5.5%, front +0.5%. Windows sigma [+3%, +13%] and front [+5%, +25%] fail both.
sph_accuracy_test(gravity_current gravity_current
  "sigma_error_t1>=0.03 sigma_error_t1<=0.13 front_error_t1>=0.05 front_error_t1<=0.25"
  --set numerics.spacing=1e-3 --set fluid.0.min=[-0.02,5e-4] --set fluid.0.max=[0.02,0.0105]
  --set time.end=1.0)
# The visco-elastic drops' main-body width (scripts/accuracy/measure.py body_width): exact on a
# lattice disc with a pair of particles detached from it and one connected to it.
add_test(NAME measure_body_width COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_body_width.py)
set_tests_properties(measure_body_width PROPERTIES LABELS validation TIMEOUT 60)
# The gravity current's reference: the lubrication PDE solver against the exact similarity solution
# (front and RMS half-width within 1e-5 measured; from a block, the x_N^5 rate within 1e-5 of
# eta_N^5 beta q^3). 0.1% is far above the solver's error and below any wrong constant or flux
# (a flux 2% too large gives 2%; the total area in place of the half puts x_N 2^(3/5) = 1.52 times out).
add_test(NAME lubrication_self_check
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/accuracy/lubrication.py --quick)
set_tests_properties(lubrication_self_check PROPERTIES LABELS validation TIMEOUT 120)
