/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/quantity_list.h - every quantity flatride exports, one line each (no include guard:
 * included with a definition of FR_QUANTITY, see flatride/quantity.h):
 *   FR_QUANTITY(stem, suffix, kind, flags, name, short name, symbol, SI unit, meaning, reference)
 * The id is stem + suffix; a member of a family puts its index between them. name NULL: the
 * value list names the value by the note its figure gives it.
 */
FR_QUANTITY(a, _per_s2, FR_QK_PER_S2, 0,
            NULL, "a", "a", "1/s^2",
            "(kf + kr)/Ms", "")
FR_QUANTITY(beat, _hz, FR_QK_FREQUENCY, 0,
            NULL, "beat", "|f1 - f2|", "Hz",
            "|f1 - f2| (heterodyning)", "")
FR_QUANTITY(body_period_2dof, _s, FR_QK_TIME, 0,
            "body period 1/f1 (2-DOF eigenvalue)", "body period 2dof", "1/f1", "s",
            "1/f1, f1 the lower 2-DOF eigenfrequency", "")
FR_QUANTITY(body_period_simple, _s, FR_QK_TIME, 0,
            "body period 1/fs, tire rigid", "body period simple", "1/fs", "s",
            "1/fs, fs = sqrt(ks/ms)/2pi: the course's period (slide 24) behind amax = ks h/ms", "slide 24")
FR_QUANTITY(bounce_freq_approx, _hz, FR_QK_FREQUENCY, 0,
            "bounce frequency, course approximation", "bounce freq approx", "", "Hz",
            "course approximation (slide 99)", "slide 99")
FR_QUANTITY(bounce_freq, _hz, FR_QK_FREQUENCY, 0,
            "bounce frequency (exact)", "bounce freq", "", "Hz",
            "principal mode whose node lies outside the wheelbase (exact)", "")
FR_QUANTITY(bounce, _hz, FR_QK_FREQUENCY, 0,
            "bounce frequency", "bounce", "fz", "Hz",
            "bounce frequency", "")
FR_QUANTITY(bounce_to_pitch_ratio, , FR_QK_NUMBER, 0,
            NULL, "bounce to pitch ratio", "fz/f\xce\xb8", "1",
            "bounce to pitch ratio", "")
FR_QUANTITY(bounce_uncoupled, _hz, FR_QK_FREQUENCY, 0,
            NULL, "bounce uncoupled", "fz", "Hz",
            "sqrt(a)/2pi", "")
FR_QUANTITY(bump_height, _m, FR_QK_LENGTH, 0,
            NULL, "bump height", "h", "m",
            "bump height", "")
FR_QUANTITY(c, _per_s2, FR_QK_PER_S2, 0,
            NULL, "c", "c", "1/s^2",
            "(kf lf^2 + kr lr^2)/J", "")
FR_QUANTITY(cg_height, _m, FR_QK_LENGTH, 0,
            NULL, "cg height", "hcg", "m",
            "cg height", "")
FR_QUANTITY(cg_to_front, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            NULL, "cg to front", "lf", "m",
            "cg to front", "")
FR_QUANTITY(coupled_rms_theta, _rad, FR_QK_ANGLE, 0,
            NULL, "coupled RMS pitch", "\xce\xb8 RMS", "rad",
            "coupled RMS pitch", "")
FR_QUANTITY(coupling_coefficient, _m_per_s2, FR_QK_ACCELERATION, 0,
            NULL, "coupling coefficient", "b", "m/s^2",
            "b = (kr lr - kf lf)/Ms (per rad of pitch); 0 = uncoupled", "")
FR_QUANTITY(course_freq_about_h, _hz, FR_QK_FREQUENCY, FR_QF_COURSE,
            NULL, "course freq about h", "fH", "Hz",
            "slide 101 with its factor 2 on the axle rates (erratum: sqrt(2) high)", "slide 101")
FR_QUANTITY(course_freq_about_j, _hz, FR_QK_FREQUENCY, FR_QF_COURSE,
            NULL, "course freq about j", "fJ", "Hz",
            "slide 101 with its factor 2 (erratum)", "slide 101")
FR_QUANTITY(course_overstatement, , FR_QK_NUMBER, FR_QF_COURSE,
            "slide 68's F/mus over the correct F/ms", "course overstatement", "ms/mus", "1",
            "ms/mus: slide 68's F/mus over the correct F/ms", "slide 68")
FR_QUANTITY(criteria_evaluated, , FR_QK_NUMBER, 0,
            NULL, "criteria evaluated", "", "1",
            "criteria evaluated", "")
FR_QUANTITY(criteria_passed, , FR_QK_NUMBER, 0,
            NULL, "criteria passed", "", "1",
            "criteria passed", "")
FR_QUANTITY(critical_damping, _n_s_per_m, FR_QK_DAMPING, 0,
            "critical damping", "critical damping", "cc", "N*s/m",
            "critical damping", "")
FR_QUANTITY(d_max, _m, FR_QK_LENGTH, 0,
            "largest tire deflection d", "d max", "d", "m",
            "(Ws + Wus)/k", "")
FR_QUANTITY(damping_ratio, , FR_QK_NUMBER, 0,
            "damping ratio \xce\xb6", "damping ratio", "\xce\xb6", "1",
            "cs / 2 sqrt(ks ms)", "")
FR_QUANTITY(design_deflection_for_freq, _m, FR_QK_LENGTH, 0,
            "static deflection for the design frequency", "design deflection for freq", "ds", "m",
            "g/(2 pi f)^2 at design_freq", "")
FR_QUANTITY(design_freq_for_deflection, _hz, FR_QK_FREQUENCY, 0,
            "body frequency for the design static deflection", "design freq for deflection", "fn", "Hz",
            "sqrt(g/d)/2pi at design_static_deflection", "")
FR_QUANTITY(design_freq, _hz, FR_QK_FREQUENCY, 0,
            "design body frequency", "design freq", "fn", "Hz",
            "study.design_freq", "")
FR_QUANTITY(design_mass_for_deflection, _kg, FR_QK_MASS, 0,
            "sprung mass for the design static deflection", "design mass for deflection", "ms", "kg",
            "ks d/g at design_static_deflection", "")
FR_QUANTITY(design_mass_for_freq, _kg, FR_QK_MASS, 0,
            "sprung mass for the design frequency", "design mass for freq", "ms", "kg",
            "ks/(2 pi f)^2 at design_freq", "")
FR_QUANTITY(design_speed, _m_per_s, FR_QK_SPEED, 0,
            "design speed", "design speed", "V", "m/s",
            "design speed", "")
FR_QUANTITY(design_static_deflection, _m, FR_QK_LENGTH, 0,
            "design static deflection", "design static deflection", "ds", "m",
            "study.design_static_deflection", "")
FR_QUANTITY(dynamic_index, , FR_QK_NUMBER, 0,
            "dynamic index DI = K\xc2\xb2/(lf lr)", "dynamic index", "DI", "1",
            "K^2/(lf lr)", "")
FR_QUANTITY(f1, _hz, FR_QK_FREQUENCY, 0,
            NULL, "f1", "f1", "Hz",
            "higher principal frequency", "")
FR_QUANTITY(f2, _hz, FR_QK_FREQUENCY, 0,
            NULL, "f2", "f2", "Hz",
            "lower principal frequency", "")
FR_QUANTITY(freq_about_h, _hz, FR_QK_FREQUENCY, 0,
            NULL, "freq about h", "fH", "Hz",
            "equals the mode with node at H", "")
FR_QUANTITY(freq_about_j, _hz, FR_QK_FREQUENCY, 0,
            NULL, "freq about j", "fJ", "Hz",
            "equals the mode with node at J", "")
FR_QUANTITY(frequency_change, , FR_QK_NUMBER, 0,
            NULL, "frequency change", "fkerb/fladen - 1", "1",
            "kerb/laden - 1", "")
FR_QUANTITY(front_end, _hz, FR_QK_FREQUENCY, 0,
            "front end frequency", "front end", "ff", "Hz",
            "front axle rate on Ms lr/l", "")
FR_QUANTITY(front_overhang, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            NULL, "front overhang", "", "m",
            "front overhang", "")
FR_QUANTITY(front_to_rear_rate_ratio, , FR_QK_NUMBER, 0,
            NULL, "front to rear rate ratio", "kf/kr", "1",
            "kf/kr (criterion 1 needs <= 0.70)", "")
FR_QUANTITY(front_wheel_hop_antiphase, _hz, FR_QK_FREQUENCY, 0,
            NULL, "front wheel hop antiphase", "fus", "Hz",
            "front wheel hop antiphase", "")
FR_QUANTITY(front_wheel_hop_in_phase, _hz, FR_QK_FREQUENCY, 0,
            NULL, "front wheel hop in phase", "fus", "Hz",
            "front wheel hop in phase", "")
FR_QUANTITY(gd_n0, _m3, FR_QK_ELEVATION_PSD, 0,
            "class level Gd(n0) at the ISO reference wavenumber", "gd n0", "Gd(n0)", "m^3",
            "class Gd at road_ref_wavenumber (ISO: 0.1 cycle/m)", "")
FR_QUANTITY(gillespie, _rms_m_per_s2, FR_QK_ACCELERATION, 0,
            "RMS body acceleration, {band}", "gillespie RMS", "a RMS", "m/s^2",
            "RMS body acceleration, {band}", "")
FR_QUANTITY(gillespie, _road_accel_rms_m_per_s2, FR_QK_ACCELERATION, 0,
            NULL, "gillespie road body acceleration RMS", "zr'' RMS", "m/s^2",
            "gillespie road body acceleration RMS", "")
FR_QUANTITY(gillespie, _road_accel_top_octave_share, FR_QK_NUMBER, 0,
            NULL, "gillespie road body acceleration top octave share", "", "1",
            "gillespie road body acceleration top octave share", "")
FR_QUANTITY(gillespie, _weighted_rms_m_per_s2, FR_QK_ACCELERATION, 0,
            "ISO 2631-1 Wk-weighted RMS acceleration", "gillespie weighted RMS", "aw", "m/s^2",
            "ISO 2631-1 Wk-weighted RMS acceleration", "")
FR_QUANTITY(half_accel_max, _m_per_s2, FR_QK_ACCELERATION, 0,
            NULL, "half car, body acceleration max", "zs'' max", "m/s^2",
            "half car, body acceleration max", "")
FR_QUANTITY(half_accel_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, body acceleration max", "", "s",
            "half car, body acceleration max", "")
FR_QUANTITY(half_accel_min, _m_per_s2, FR_QK_ACCELERATION, 0,
            NULL, "half car, body acceleration min", "zs'' min", "m/s^2",
            "half car, body acceleration min", "")
FR_QUANTITY(half_accel_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, body acceleration min", "", "s",
            "half car, body acceleration min", "")
FR_QUANTITY(half_delayed_pitch_max, _rad, FR_QK_ANGLE, 0,
            NULL, "half car, delayed pitch max", "\xce\xb8 max", "rad",
            "rear wheel after l/V", "")
FR_QUANTITY(half_delayed_sprung_max, _m, FR_QK_LENGTH, 0,
            NULL, "half car, delayed body displacement max", "zs max", "m",
            "rear wheel after l/V", "")
FR_QUANTITY(half_front_airborne, _s, FR_QK_TIME, 0,
            "time with the tire off the road (half car, front)", "half car, front airborne", "", "s",
            "time with the tire off the road (half car, front)", "")
FR_QUANTITY(half_front_bump_past, _m, FR_QK_LENGTH, 0,
            "largest travel past the bump stop (half car, front; < 0: room left)", "half car, front bump past", "", "m",
            "largest travel past the bump stop (half car, front; < 0: room left)", "")
FR_QUANTITY(half_front_bump_stop, _s, FR_QK_TIME, 0,
            "suspension reaches the bump stop (half car, front)", "half car, front bump stop", "", "s",
            "suspension reaches the bump stop (half car, front)", "")
FR_QUANTITY(half_front_droop_past, _m, FR_QK_LENGTH, 0,
            "largest travel past full droop (half car, front; < 0: room left)", "half car, front droop past", "", "m",
            "largest travel past full droop (half car, front; < 0: room left)", "")
FR_QUANTITY(half_front_droop_stop, _s, FR_QK_TIME, 0,
            "suspension reaches full droop (half car, front)", "half car, front droop stop", "", "s",
            "suspension reaches full droop (half car, front)", "")
FR_QUANTITY(half_front_lift_off, _s, FR_QK_TIME, 0,
            "wheel lift-off: first time the tire force is below 0 (half car, front)", "half car, front lift off", "t", "s",
            "wheel lift-off: first time the tire force is below 0 (half car, front)", "")
FR_QUANTITY(half_front_static_tire_load, _n, FR_QK_FORCE, 0,
            "static tire load (half car, front)", "half car, front static tire load", "Ft0", "N",
            "static tire load (half car, front)", "")
FR_QUANTITY(half_front_tire_force_min, _n, FR_QK_FORCE, 0,
            "lowest tire force, static + dynamic (half car, front; < 0: off the road)", "half car, front tire force min", "Ft min", "N",
            "lowest tire force, static + dynamic (half car, front; < 0: off the road)", "")
FR_QUANTITY(half_front_tire_load_max, _n, FR_QK_FORCE, 0,
            NULL, "half car, front tire load max", "Ft max", "N",
            "half car, front tire load max", "")
FR_QUANTITY(half_front_tire_load_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, front tire load max", "", "s",
            "half car, front tire load max", "")
FR_QUANTITY(half_front_tire_load_min, _n, FR_QK_FORCE, 0,
            NULL, "half car, front tire load min", "Ft min", "N",
            "half car, front tire load min", "")
FR_QUANTITY(half_front_tire_load_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, front tire load min", "", "s",
            "half car, front tire load min", "")
FR_QUANTITY(half_front_travel_max, _m, FR_QK_LENGTH, 0,
            NULL, "half car, front suspension travel max", "zs - zus max", "m",
            "half car, front suspension travel max", "")
FR_QUANTITY(half_front_travel_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, front suspension travel max", "", "s",
            "half car, front suspension travel max", "")
FR_QUANTITY(half_front_travel_min, _m, FR_QK_LENGTH, 0,
            NULL, "half car, front suspension travel min", "zs - zus min", "m",
            "half car, front suspension travel min", "")
FR_QUANTITY(half_front_travel_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, front suspension travel min", "", "s",
            "half car, front suspension travel min", "")
FR_QUANTITY(half_front_unsprung_max, _m, FR_QK_LENGTH, 0,
            NULL, "half car, front wheel displacement max", "zus max", "m",
            "half car, front wheel displacement max", "")
FR_QUANTITY(half_front_unsprung_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, front wheel displacement max", "", "s",
            "half car, front wheel displacement max", "")
FR_QUANTITY(half_front_wheel_deflection_max, _m, FR_QK_LENGTH, 0,
            NULL, "half car, front wheel deflection max", "zus - zr max", "m",
            "half car, front wheel deflection max", "")
FR_QUANTITY(half_front_wheel_deflection_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, front wheel deflection max", "", "s",
            "half car, front wheel deflection max", "")
FR_QUANTITY(half_front_wheel_deflection_min, _m, FR_QK_LENGTH, 0,
            NULL, "half car, front wheel deflection min", "zus - zr min", "m",
            "half car, front wheel deflection min", "")
FR_QUANTITY(half_front_wheel_deflection_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, front wheel deflection min", "", "s",
            "half car, front wheel deflection min", "")
FR_QUANTITY(half_pitch_max, _rad, FR_QK_ANGLE, 0,
            "largest pitch angle (half car)", "half car, pitch max", "\xce\xb8 max", "rad",
            "largest pitch angle (half car)", "")
FR_QUANTITY(half_pitch_max_time, _s, FR_QK_TIME, 0,
            "time of the " "largest pitch angle (half car)", "half car, pitch max", "", "s",
            "time of the " "largest pitch angle (half car)", "")
FR_QUANTITY(half_pitch_min, _rad, FR_QK_ANGLE, 0,
            NULL, "half car, pitch min", "\xce\xb8 min", "rad",
            "half car, pitch min", "")
FR_QUANTITY(half_pitch_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, pitch min", "", "s",
            "half car, pitch min", "")
FR_QUANTITY(half_rear_airborne, _s, FR_QK_TIME, 0,
            "time with the tire off the road (half car, rear)", "half car, rear airborne", "", "s",
            "time with the tire off the road (half car, rear)", "")
FR_QUANTITY(half_rear_bump_past, _m, FR_QK_LENGTH, 0,
            "largest travel past the bump stop (half car, rear; < 0: room left)", "half car, rear bump past", "", "m",
            "largest travel past the bump stop (half car, rear; < 0: room left)", "")
FR_QUANTITY(half_rear_bump_stop, _s, FR_QK_TIME, 0,
            "suspension reaches the bump stop (half car, rear)", "half car, rear bump stop", "", "s",
            "suspension reaches the bump stop (half car, rear)", "")
FR_QUANTITY(half_rear_droop_past, _m, FR_QK_LENGTH, 0,
            "largest travel past full droop (half car, rear; < 0: room left)", "half car, rear droop past", "", "m",
            "largest travel past full droop (half car, rear; < 0: room left)", "")
FR_QUANTITY(half_rear_droop_stop, _s, FR_QK_TIME, 0,
            "suspension reaches full droop (half car, rear)", "half car, rear droop stop", "", "s",
            "suspension reaches full droop (half car, rear)", "")
FR_QUANTITY(half_rear_lift_off, _s, FR_QK_TIME, 0,
            "wheel lift-off: first time the tire force is below 0 (half car, rear)", "half car, rear lift off", "t", "s",
            "wheel lift-off: first time the tire force is below 0 (half car, rear)", "")
FR_QUANTITY(half_rear_static_tire_load, _n, FR_QK_FORCE, 0,
            "static tire load (half car, rear)", "half car, rear static tire load", "Ft0", "N",
            "static tire load (half car, rear)", "")
FR_QUANTITY(half_rear_tire_force_min, _n, FR_QK_FORCE, 0,
            "lowest tire force, static + dynamic (half car, rear; < 0: off the road)", "half car, rear tire force min", "Ft min", "N",
            "lowest tire force, static + dynamic (half car, rear; < 0: off the road)", "")
FR_QUANTITY(half_rear_tire_load_max, _n, FR_QK_FORCE, 0,
            NULL, "half car, rear tire load max", "Ft max", "N",
            "half car, rear tire load max", "")
FR_QUANTITY(half_rear_tire_load_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, rear tire load max", "", "s",
            "half car, rear tire load max", "")
FR_QUANTITY(half_rear_tire_load_min, _n, FR_QK_FORCE, 0,
            NULL, "half car, rear tire load min", "Ft min", "N",
            "half car, rear tire load min", "")
FR_QUANTITY(half_rear_tire_load_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, rear tire load min", "", "s",
            "half car, rear tire load min", "")
FR_QUANTITY(half_rear_travel_max, _m, FR_QK_LENGTH, 0,
            NULL, "half car, rear suspension travel max", "zs - zus max", "m",
            "half car, rear suspension travel max", "")
FR_QUANTITY(half_rear_travel_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, rear suspension travel max", "", "s",
            "half car, rear suspension travel max", "")
FR_QUANTITY(half_rear_travel_min, _m, FR_QK_LENGTH, 0,
            NULL, "half car, rear suspension travel min", "zs - zus min", "m",
            "half car, rear suspension travel min", "")
FR_QUANTITY(half_rear_travel_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, rear suspension travel min", "", "s",
            "half car, rear suspension travel min", "")
FR_QUANTITY(half_rear_unsprung_max, _m, FR_QK_LENGTH, 0,
            NULL, "half car, rear wheel displacement max", "zus max", "m",
            "half car, rear wheel displacement max", "")
FR_QUANTITY(half_rear_unsprung_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, rear wheel displacement max", "", "s",
            "half car, rear wheel displacement max", "")
FR_QUANTITY(half_rear_wheel_deflection_max, _m, FR_QK_LENGTH, 0,
            NULL, "half car, rear wheel deflection max", "zus - zr max", "m",
            "half car, rear wheel deflection max", "")
FR_QUANTITY(half_rear_wheel_deflection_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, rear wheel deflection max", "", "s",
            "half car, rear wheel deflection max", "")
FR_QUANTITY(half_rear_wheel_deflection_min, _m, FR_QK_LENGTH, 0,
            NULL, "half car, rear wheel deflection min", "zus - zr min", "m",
            "half car, rear wheel deflection min", "")
FR_QUANTITY(half_rear_wheel_deflection_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, rear wheel deflection min", "", "s",
            "half car, rear wheel deflection min", "")
FR_QUANTITY(half_rms_accel, _m_per_s2, FR_QK_ACCELERATION, 0,
            "RMS body acceleration (half car)", "half car, RMS body acceleration", "zs'' RMS", "m/s^2",
            "RMS body acceleration (half car)", "")
FR_QUANTITY(half_rms_window_end, _s, FR_QK_TIME, 0,
            NULL, "half car, RMS window end", "", "s",
            "half car, RMS window end", "")
FR_QUANTITY(half_rms_window_start, _s, FR_QK_TIME, 0,
            NULL, "half car, RMS window start", "", "s",
            "half car, RMS window start", "")
FR_QUANTITY(half_simultaneous_accel_max, _m_per_s2, FR_QK_ACCELERATION, 0,
            NULL, "half car, simultaneous body acceleration max", "zs'' max", "m/s^2",
            "both wheels at once", "")
FR_QUANTITY(half_simultaneous_pitch_max, _rad, FR_QK_ANGLE, 0,
            NULL, "half car, simultaneous pitch max", "\xce\xb8 max", "rad",
            "both wheels at once", "")
FR_QUANTITY(half_simultaneous_pitch_min, _rad, FR_QK_ANGLE, 0,
            NULL, "half car, simultaneous pitch min", "\xce\xb8 min", "rad",
            "both wheels at once", "")
FR_QUANTITY(half_simultaneous_rms_accel, _m_per_s2, FR_QK_ACCELERATION, 0,
            NULL, "half car, simultaneous RMS body acceleration", "zs'' RMS", "m/s^2",
            "both wheels at once", "")
FR_QUANTITY(half_simultaneous_sprung_max, _m, FR_QK_LENGTH, 0,
            NULL, "half car, simultaneous body displacement max", "zs max", "m",
            "both wheels at once", "")
FR_QUANTITY(half_sprung_max, _m, FR_QK_LENGTH, 0,
            NULL, "half car, body displacement max", "zs max", "m",
            "half car, body displacement max", "")
FR_QUANTITY(half_sprung_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "half car, body displacement max", "", "s",
            "half car, body displacement max", "")
FR_QUANTITY(half_sprung_min, _m, FR_QK_LENGTH, 0,
            NULL, "half car, body displacement min", "zs min", "m",
            "half car, body displacement min", "")
FR_QUANTITY(hop_freq_damped_2dof, _hz, FR_QK_FREQUENCY, 0,
            NULL, "hop freq damped 2dof", "fd", "Hz",
            "wheel-hop mode of the damped 2-DOF system: Im(lambda)/2pi", "")
FR_QUANTITY(hop_freq_exact, _hz, FR_QK_FREQUENCY, 0,
            "wheel-hop frequency (2-DOF)", "hop freq exact", "fus", "Hz",
            "wheel-hop frequency (2-DOF)", "")
FR_QUANTITY(hop_freq_parallel, _hz, FR_QK_FREQUENCY, 0,
            "wheel-hop frequency, tire and spring", "hop freq parallel", "fus", "Hz",
            "wheel-hop frequency, tire and spring", "")
FR_QUANTITY(hop_freq_tire, _hz, FR_QK_FREQUENCY, 0,
            "wheel-hop frequency, tire alone", "hop freq tire", "fus", "Hz",
            "wheel-hop frequency, tire alone", "")
FR_QUANTITY(hop_freq_undamped_2dof, _hz, FR_QK_FREQUENCY, 0,
            NULL, "hop freq undamped 2dof", "fus", "Hz",
            "wheel-hop mode of the damped 2-DOF system: |lambda|/2pi", "")
FR_QUANTITY(hop_modal_damping_ratio, , FR_QK_NUMBER, 0,
            NULL, "hop modal damping ratio", "\xce\xb6", "1",
            "wheel-hop mode: -Re(lambda)/|lambda|", "")
FR_QUANTITY(hop_speed, _m_per_s, FR_QK_SPEED, 0,
            "speed at which the wheel turns at wheel-hop frequency", "hop speed", "V", "m/s",
            "speed at which the wheel turns at the wheel-hop frequency", "")
FR_QUANTITY(imbalance_mass, _kg, FR_QK_MASS, 0,
            "imbalance mass", "imbalance mass", "m", "kg",
            "imbalance mass", "")
FR_QUANTITY(imbalance_radius, _m, FR_QK_LENGTH, 0,
            "imbalance radius", "imbalance radius", "r", "m",
            "imbalance radius", "")
FR_QUANTITY(iso, _gd_n0_m3, FR_QK_ELEVATION_PSD, 0,
            NULL, "iso a gd n0", "Gd(n0)", "m^3",
            "iso a gd n0", "")
FR_QUANTITY(iso, _phi_omega0_m3, FR_QK_ELEVATION_PSD, FR_QF_UNLISTED,
            NULL, "iso a phi omega0", "\xce\xa6(\xce\xa9" "0)", "m^3",
            "iso a phi omega0", "")
FR_QUANTITY(iso, _rms_m_per_s2, FR_QK_ACCELERATION, 0,
            "RMS body acceleration, {band}", "iso RMS", "a RMS", "m/s^2",
            "RMS body acceleration, {band}", "")
FR_QUANTITY(iso, _road_accel_rms_m_per_s2, FR_QK_ACCELERATION, 0,
            NULL, "iso road body acceleration RMS", "zr'' RMS", "m/s^2",
            "iso road body acceleration RMS", "")
FR_QUANTITY(iso, _road_accel_top_octave_share, FR_QK_NUMBER, 0,
            NULL, "iso road body acceleration top octave share", "", "1",
            "iso road body acceleration top octave share", "")
FR_QUANTITY(iso, _weighted_rms_m_per_s2, FR_QK_ACCELERATION, 0,
            "ISO 2631-1 Wk-weighted RMS acceleration", "iso weighted RMS", "aw", "m/s^2",
            "ISO 2631-1 Wk-weighted RMS acceleration", "")
FR_QUANTITY(kerb_damping_ratio, , FR_QK_NUMBER, 0,
            NULL, "kerb damping ratio", "\xce\xb6", "1",
            "kerb damping ratio", "")
FR_QUANTITY(kerb_hop_eigen, _hz, FR_QK_FREQUENCY, 0,
            NULL, "kerb hop eigen", "f2", "Hz",
            "2-DOF", "")
FR_QUANTITY(kerb_sprung_eigen, _hz, FR_QK_FREQUENCY, 0,
            NULL, "kerb body displacement eigen", "f1", "Hz",
            "2-DOF", "")
FR_QUANTITY(kerb_sprung, _hz, FR_QK_FREQUENCY, 0,
            "body frequency, kerb", "kerb body displacement", "fs", "Hz",
            "sqrt(ks/ms)/2pi", "")
FR_QUANTITY(kerb_static_deflection, _m, FR_QK_LENGTH, 0,
            NULL, "kerb static deflection", "ds", "m",
            "kerb static deflection", "")
FR_QUANTITY(l_min, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            "shortest road wavelength the wheel follows, l", "l min", "l", "m",
            "V pi sqrt(mus/k)", "")
FR_QUANTITY(laden_damping_ratio, , FR_QK_NUMBER, 0,
            NULL, "laden damping ratio", "\xce\xb6", "1",
            "laden damping ratio", "")
FR_QUANTITY(laden_sprung_eigen, _hz, FR_QK_FREQUENCY, 0,
            NULL, "laden body displacement eigen", "f1", "Hz",
            "2-DOF", "")
FR_QUANTITY(laden_sprung, _hz, FR_QK_FREQUENCY, 0,
            "body frequency, laden", "laden body displacement", "fs", "Hz",
            "sqrt(ks/ms)/2pi", "")
FR_QUANTITY(laden_static_deflection, _m, FR_QK_LENGTH, 0,
            NULL, "laden static deflection", "ds", "m",
            "laden static deflection", "")
FR_QUANTITY(lag, _s, FR_QK_TIME, 0,
            "delay of the rear wheel l/V", "lag", "tlag", "s",
            "delay of the rear wheel l/V", "")
FR_QUANTITY(length, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            NULL, "length", "l", "m",
            "length", "")
FR_QUANTITY(lmv_mass_reduction, , FR_QK_NUMBER, FR_QF_UNLISTED,
            "sprung mass reduction", "lmv mass reduction", "", "1",
            "share of the sprung mass taken off (LMV retune table)", "")
FR_QUANTITY(lmv_sprung_mass, _kg, FR_QK_MASS, FR_QF_UNLISTED,
            "reduced sprung mass ms", "lmv sprung mass", "ms", "kg",
            "sprung mass after the reduction (LMV retune table)", "")
FR_QUANTITY(lmv_fixed_sprung_freq, _hz, FR_QK_FREQUENCY, FR_QF_UNLISTED,
            "body frequency with ks kept", "lmv fixed sprung freq", "f1", "Hz",
            "body frequency of the reduced mass on the original spring (LMV retune table)", "")
FR_QUANTITY(lmv_retuned_spring_rate, _n_per_m, FR_QK_STIFFNESS, FR_QF_UNLISTED,
            "retuned spring rate ks", "lmv retuned spring rate", "ks", "N/m",
            "spring rate that keeps the body frequency (LMV retune table)", "")
FR_QUANTITY(lmv_retuned_sprung_freq, _hz, FR_QK_FREQUENCY, FR_QF_UNLISTED,
            "retuned body frequency", "lmv retuned sprung freq", "f1", "Hz",
            "body frequency on the retuned spring (LMV retune table)", "")
FR_QUANTITY(lmv_retuned_hop_freq, _hz, FR_QK_FREQUENCY, FR_QF_UNLISTED,
            "retuned wheel-hop frequency", "lmv retuned hop freq", "f2", "Hz",
            "wheel-hop frequency on the retuned spring (LMV retune table)", "")
FR_QUANTITY(lmv_retuned_sprung_freq_2dof, _hz, FR_QK_FREQUENCY, FR_QF_UNLISTED,
            "retuned body frequency (2-DOF eigenvalue)", "lmv retuned sprung freq 2dof", "f1", "Hz",
            "lower 2-DOF eigenfrequency on the retuned spring (LMV retune table)", "")
FR_QUANTITY(lmv_sprung_to_unsprung_ratio, , FR_QK_NUMBER, FR_QF_UNLISTED,
            "sprung to unsprung mass ratio ms/mus", "lmv sprung to unsprung ratio", "ms/mus", "1",
            "ms/mus after the reduction (LMV retune table)", "")
FR_QUANTITY(lmv_retuned_damping_ratio, , FR_QK_NUMBER, FR_QF_UNLISTED,
            "retuned damping ratio", "lmv retuned damping ratio", "\xce\xb6", "1",
            "damping ratio with the damper kept on the retuned spring (LMV retune table)", "")
FR_QUANTITY(mass_ratio, , FR_QK_NUMBER, 0,
            "mass ratio \xce\xbc = mus/ms", "mass ratio", "mus/ms", "1",
            "mass ratio \xce\xbc = mus/ms", "")
FR_QUANTITY(mean_end, _hz, FR_QK_FREQUENCY, 0,
            "mean of the end frequencies, kept across the family", "mean end", "(ff + fr)/2", "Hz",
            "kept constant across the family", "")
FR_QUANTITY(natural_freq, _hz, FR_QK_FREQUENCY, 0,
            NULL, "natural freq", "fn", "Hz",
            "natural frequency", "")
FR_QUANTITY(node_bounce_approx, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            "bounce node from the approximate frequency", "node bounce approx", "", "m",
            "from the approximate frequency (slide 99)", "slide 99")
FR_QUANTITY(node_bounce, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            "bounce node (+ ahead of the c.g.)", "node bounce", "", "m",
            "+ ahead of the c.g.", "")
FR_QUANTITY(node_pitch_approx, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            "pitch node from the approximate frequency", "node pitch approx", "", "m",
            "from the approximate frequency (slide 99)", "slide 99")
FR_QUANTITY(node_pitch, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            "pitch node (+ ahead of the c.g.)", "node pitch", "", "m",
            "+ ahead of the c.g.", "")
FR_QUANTITY(olley_input_freq_ratio, , FR_QK_NUMBER, FR_QF_UNLISTED,
            "front to rear frequency ratio ff/fr", "olley input freq ratio", "ff/fr", "1",
            "ff/fr of a row of the flat-ride bump table", "")
FR_QUANTITY(olley_input_rms_theta_damped, _rad, FR_QK_ANGLE, FR_QF_UNLISTED,
            "RMS pitch, spring and damper", "olley input rms theta damped", "\xce\xb8 RMS", "rad",
            "RMS pitch over the bump through spring and damper (flat-ride bump table)", "")
FR_QUANTITY(olley_input_rms_theta_spring, _rad, FR_QK_ANGLE, FR_QF_UNLISTED,
            "RMS pitch, spring only", "olley input rms theta spring", "\xce\xb8 RMS", "rad",
            "RMS pitch over the bump through the spring only (flat-ride bump table)", "")
FR_QUANTITY(olley_input_peak_theta_damped, _rad, FR_QK_ANGLE, FR_QF_UNLISTED,
            "peak pitch, spring and damper", "olley input peak theta damped", "|\xce\xb8| max", "rad",
            "largest |pitch| over the bump through spring and damper (flat-ride bump table)", "")
FR_QUANTITY(olley_input_peak_theta_spring, _rad, FR_QK_ANGLE, FR_QF_UNLISTED,
            "peak pitch, spring only", "olley input peak theta spring", "|\xce\xb8| max", "rad",
            "largest |pitch| over the bump through the spring only (flat-ride bump table)", "")
FR_QUANTITY(optimum_ratio_100mph, , FR_QK_NUMBER, 0,
            NULL, "optimum ratio 100mph", "ff/fr", "1",
            "optimum ratio 100mph", "")
FR_QUANTITY(optimum_ratio_40mph, , FR_QK_NUMBER, 0,
            NULL, "optimum ratio 40mph", "ff/fr", "1",
            "optimum ratio 40mph", "")
FR_QUANTITY(optimum_ratio_design_speed, , FR_QK_NUMBER, 0,
            "ff/fr of the flattest ride at the design speed", "optimum ratio design speed", "ff/fr", "1",
            "ff/fr of the flattest ride at the design speed", "")
FR_QUANTITY(own_ratio, , FR_QK_NUMBER, 0,
            "the vehicle's ff/fr", "own ratio", "ff/fr", "1",
            "the vehicle's ff/fr", "")
FR_QUANTITY(own_ratio_optimal_speed, _m_per_s, FR_QK_SPEED, 0,
            NULL, "own ratio optimal speed", "V", "m/s",
            "own ratio optimal speed", "")
FR_QUANTITY(own_rms_theta, _rad, FR_QK_ANGLE, 0,
            "RMS pitch of the vehicle's own ff/fr", "own RMS pitch", "\xce\xb8 RMS", "rad",
            "RMS pitch of the vehicle's own ff/fr", "")
FR_QUANTITY(peak_transmissibility, , FR_QK_NUMBER, 0,
            NULL, "peak transmissibility", "T max", "1",
            "at fn, zeta 0.15", "")
FR_QUANTITY(percussion_h, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            "centre of percussion H, ahead of the c.g.", "percussion h", "r", "m",
            "centre of percussion H, ahead of the c.g.", "")
FR_QUANTITY(percussion_j, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            "centre of percussion J, behind the c.g.", "percussion j", "s", "m",
            "centre of percussion J, behind the c.g.", "")
FR_QUANTITY(pitch_freq_approx, _hz, FR_QK_FREQUENCY, 0,
            "pitch frequency, course approximation", "pitch freq approx", "", "Hz",
            "course approximation (slide 99)", "slide 99")
FR_QUANTITY(pitch_freq, _hz, FR_QK_FREQUENCY, 0,
            "pitch frequency (exact)", "pitch freq", "", "Hz",
            "principal mode whose node lies inside the wheelbase (exact)", "")
FR_QUANTITY(pitch, _hz, FR_QK_FREQUENCY, 0,
            "pitch frequency", "pitch", "f\xce\xb8", "Hz",
            "pitch frequency", "")
FR_QUANTITY(pitch_uncoupled, _hz, FR_QK_FREQUENCY, 0,
            NULL, "pitch uncoupled", "f\xce\xb8", "Hz",
            "sqrt(c)/2pi", "")
FR_QUANTITY(quarter_accel_max, _m_per_s2, FR_QK_ACCELERATION, 0,
            "largest body acceleration (quarter car)", "quarter car, body acceleration max", "zs'' max", "m/s^2",
            "largest body acceleration (quarter car)", "")
FR_QUANTITY(quarter_accel_max_time, _s, FR_QK_TIME, 0,
            "time of the " "largest body acceleration (quarter car)", "quarter car, body acceleration max", "", "s",
            "time of the " "largest body acceleration (quarter car)", "")
FR_QUANTITY(quarter_accel_min, _m_per_s2, FR_QK_ACCELERATION, 0,
            NULL, "quarter car, body acceleration min", "zs'' min", "m/s^2",
            "quarter car, body acceleration min", "")
FR_QUANTITY(quarter_accel_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "quarter car, body acceleration min", "", "s",
            "quarter car, body acceleration min", "")
FR_QUANTITY(quarter_airborne, _s, FR_QK_TIME, 0,
            "time with the tire off the road (quarter car)", "quarter car, airborne", "", "s",
            "time with the tire off the road (quarter car)", "")
FR_QUANTITY(quarter_bump_past, _m, FR_QK_LENGTH, 0,
            "largest travel past the bump stop (quarter car; < 0: room left)", "quarter car, bump past", "", "m",
            "largest travel past the bump stop (quarter car; < 0: room left)", "")
FR_QUANTITY(quarter_bump_stop, _s, FR_QK_TIME, 0,
            "suspension reaches the bump stop (quarter car)", "quarter car, bump stop", "", "s",
            "suspension reaches the bump stop (quarter car)", "")
FR_QUANTITY(quarter_droop_past, _m, FR_QK_LENGTH, 0,
            "largest travel past full droop (quarter car; < 0: room left)", "quarter car, droop past", "", "m",
            "largest travel past full droop (quarter car; < 0: room left)", "")
FR_QUANTITY(quarter_droop_stop, _s, FR_QK_TIME, 0,
            "suspension reaches full droop (quarter car)", "quarter car, droop stop", "", "s",
            "suspension reaches full droop (quarter car)", "")
FR_QUANTITY(quarter_lift_off, _s, FR_QK_TIME, 0,
            "wheel lift-off: first time the tire force is below 0 (quarter car)", "quarter car, lift off", "t", "s",
            "wheel lift-off: first time the tire force is below 0 (quarter car)", "")
FR_QUANTITY(quarter_rms_accel, _m_per_s2, FR_QK_ACCELERATION, 0,
            "RMS body acceleration (quarter car)", "quarter car, RMS body acceleration", "zs'' RMS", "m/s^2",
            "RMS body acceleration (quarter car)", "")
FR_QUANTITY(quarter_rms_window_end, _s, FR_QK_TIME, 0,
            NULL, "quarter car, RMS window end", "", "s",
            "quarter car, RMS window end", "")
FR_QUANTITY(quarter_rms_window_start, _s, FR_QK_TIME, 0,
            NULL, "quarter car, RMS window start", "", "s",
            "quarter car, RMS window start", "")
FR_QUANTITY(quarter_sprung_max, _m, FR_QK_LENGTH, 0,
            NULL, "quarter car, body displacement max", "zs max", "m",
            "quarter car, body displacement max", "")
FR_QUANTITY(quarter_sprung_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "quarter car, body displacement max", "", "s",
            "quarter car, body displacement max", "")
FR_QUANTITY(quarter_sprung_min, _m, FR_QK_LENGTH, 0,
            NULL, "quarter car, body displacement min", "zs min", "m",
            "quarter car, body displacement min", "")
FR_QUANTITY(quarter_static_tire_load, _n, FR_QK_FORCE, 0,
            "static tire load (quarter car)", "quarter car, static tire load", "Ft0", "N",
            "static tire load (quarter car)", "")
FR_QUANTITY(quarter_tire_force_min, _n, FR_QK_FORCE, 0,
            "lowest tire force, static + dynamic (quarter car; < 0: off the road)", "quarter car, tire force min", "Ft min", "N",
            "lowest tire force, static + dynamic (quarter car; < 0: off the road)", "")
FR_QUANTITY(quarter_tire_load_max, _n, FR_QK_FORCE, 0,
            NULL, "quarter car, tire load max", "Ft max", "N",
            "quarter car, tire load max", "")
FR_QUANTITY(quarter_tire_load_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "quarter car, tire load max", "", "s",
            "quarter car, tire load max", "")
FR_QUANTITY(quarter_tire_load_min, _n, FR_QK_FORCE, 0,
            NULL, "quarter car, tire load min", "Ft min", "N",
            "quarter car, tire load min", "")
FR_QUANTITY(quarter_tire_load_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "quarter car, tire load min", "", "s",
            "quarter car, tire load min", "")
FR_QUANTITY(quarter_travel_max, _m, FR_QK_LENGTH, 0,
            NULL, "quarter car, suspension travel max", "zs - zus max", "m",
            "quarter car, suspension travel max", "")
FR_QUANTITY(quarter_travel_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "quarter car, suspension travel max", "", "s",
            "quarter car, suspension travel max", "")
FR_QUANTITY(quarter_travel_min, _m, FR_QK_LENGTH, 0,
            "largest suspension compression (quarter car)", "quarter car, suspension travel min", "zs - zus min", "m",
            "largest suspension compression (quarter car)", "")
FR_QUANTITY(quarter_travel_min_time, _s, FR_QK_TIME, 0,
            "time of the " "largest suspension compression (quarter car)", "quarter car, suspension travel min", "", "s",
            "time of the " "largest suspension compression (quarter car)", "")
FR_QUANTITY(quarter_unsprung_max, _m, FR_QK_LENGTH, 0,
            NULL, "quarter car, wheel displacement max", "zus max", "m",
            "quarter car, wheel displacement max", "")
FR_QUANTITY(quarter_unsprung_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "quarter car, wheel displacement max", "", "s",
            "quarter car, wheel displacement max", "")
FR_QUANTITY(quarter_wheel_deflection_max, _m, FR_QK_LENGTH, 0,
            NULL, "quarter car, wheel deflection max", "zus - zr max", "m",
            "quarter car, wheel deflection max", "")
FR_QUANTITY(quarter_wheel_deflection_max_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "quarter car, wheel deflection max", "", "s",
            "quarter car, wheel deflection max", "")
FR_QUANTITY(quarter_wheel_deflection_min, _m, FR_QK_LENGTH, 0,
            NULL, "quarter car, wheel deflection min", "zus - zr min", "m",
            "quarter car, wheel deflection min", "")
FR_QUANTITY(quarter_wheel_deflection_min_time, _s, FR_QK_TIME, FR_QF_UNLISTED,
            NULL, "quarter car, wheel deflection min", "", "s",
            "quarter car, wheel deflection min", "")
FR_QUANTITY(radius_gyration_sq, _m2, FR_QK_AREA, 0,
            NULL, "radius gyration sq", "K\xc2\xb2", "m^2",
            "K^2 = J/Ms", "")
FR_QUANTITY(rear_end, _hz, FR_QK_FREQUENCY, 0,
            "rear end frequency", "rear end", "fr", "Hz",
            "rear axle rate on Ms lf/l", "")
FR_QUANTITY(rear_overhang, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            NULL, "rear overhang", "", "m",
            "rear overhang", "")
FR_QUANTITY(rear_wheel_hop_antiphase, _hz, FR_QK_FREQUENCY, 0,
            NULL, "rear wheel hop antiphase", "fus", "Hz",
            "rear wheel hop antiphase", "")
FR_QUANTITY(rear_wheel_hop_in_phase, _hz, FR_QK_FREQUENCY, 0,
            NULL, "rear wheel hop in phase", "fus", "Hz",
            "rear wheel hop in phase", "")
FR_QUANTITY(ride_rate, _n_per_m, FR_QK_STIFFNESS, 0,
            "ride rate ks kt/(ks + kt)", "ride rate", "kcs", "N/m",
            "ride rate ks kt/(ks + kt)", "")
FR_QUANTITY(rms_accel, _m_per_s2, FR_QK_ACCELERATION, 0,
            "RMS body acceleration, {band}", "RMS body acceleration", "a RMS", "m/s^2",
            "RMS body acceleration, {band}", "")
FR_QUANTITY(rms_band_high, _hz, FR_QK_FREQUENCY, 0,
            "upper end of the RMS band", "RMS band high", "", "Hz",
            "study.rms_band", "")
FR_QUANTITY(rms_band_low, _hz, FR_QK_FREQUENCY, 0,
            "lower end of the RMS band", "RMS band low", "", "Hz",
            "study.rms_band", "")
FR_QUANTITY(rms_elevation, _m, FR_QK_LENGTH, 0,
            "RMS road elevation", "RMS elevation", "z RMS", "m",
            "RMS road elevation", "")
FR_QUANTITY(rms_theta_ratio, _rad, FR_QK_ANGLE, 0,
            NULL, "RMS pitch", "\xce\xb8 RMS", "rad",
            "RMS pitch", "")
FR_QUANTITY(road_accel_rms, _m_per_s2, FR_QK_ACCELERATION, 0,
            "road input RMS acceleration", "road body acceleration RMS", "zr'' RMS", "m/s^2",
            "road input RMS acceleration", "")
FR_QUANTITY(road_g0, _m_per_cycle, FR_QK_SLOPE_PSD, 0,
            "Gillespie road PSD level G0", "road g0", "G0", "m/cycle",
            "Gillespie slope PSD level", "")
FR_QUANTITY(road_gain_peak, , FR_QK_NUMBER, 0,
            "largest road gain", "road gain peak", "|zs/zr| max", "1",
            "largest road gain", "")
FR_QUANTITY(road_gain_peak_freq, _hz, FR_QK_FREQUENCY, 0,
            "frequency of the largest road gain", "road gain peak freq", "f", "Hz",
            "frequency of the largest road gain", "")
FR_QUANTITY(road_gd_ref, _m3, FR_QK_ELEVATION_PSD, 0,
            NULL, "road gd ref", "Gd(n0)", "m^3",
            "class level Gd at the reference wavenumber", "")
FR_QUANTITY(road_nu0, _cycle_per_m, FR_QK_WAVENUMBER, 0,
            "Gillespie break wavenumber \xce\xbd" "0", "road nu0", "\xce\xbd" "0", "cycle/m",
            "Gillespie break wavenumber \xce\xbd" "0", "")
FR_QUANTITY(road_ref_wavenumber, _cycle_per_m, FR_QK_WAVENUMBER, 0,
            NULL, "road ref wavenumber", "n0", "cycle/m",
            "reference wavenumber of the class level", "")
FR_QUANTITY(road_waviness, , FR_QK_NUMBER, 0,
            "waviness w of the class PSD (Gd ~ n^-w)", "road waviness", "w", "1",
            "Gd ~ n^-w", "")
FR_QUANTITY(roll_freq, _hz, FR_QK_FREQUENCY, 0,
            NULL, "roll freq", "f\xcf\x86", "Hz",
            "none (null, an empty CSV cell) when the vehicle has no roll data", "")
FR_QUANTITY(roll, _hz, FR_QK_FREQUENCY, 0,
            "roll frequency", "roll", "f\xcf\x86", "Hz",
            "roll frequency", "")
FR_QUANTITY(rolling_radius, _m, FR_QK_LENGTH, 0,
            "rolling radius", "rolling radius", "R", "m",
            "rolling radius", "")
FR_QUANTITY(seat_front_bounce_amplitude, , FR_QK_NUMBER, FR_QF_BODY_SCALE,
            "front seat displacement in the bounce mode", "seat front bounce amplitude", "", "1",
            "front seat displacement in the bounce mode", "")
FR_QUANTITY(seat_front_pitch_amplitude, , FR_QK_NUMBER, FR_QF_BODY_SCALE,
            "front seat displacement in the pitch mode", "seat front pitch amplitude", "", "1",
            "front seat displacement in the pitch mode", "")
FR_QUANTITY(seat_rear_bounce_amplitude, , FR_QK_NUMBER, FR_QF_BODY_SCALE,
            "rear seat displacement in the bounce mode", "seat rear bounce amplitude", "", "1",
            "rear seat displacement in the bounce mode", "")
FR_QUANTITY(seat_rear_pitch_amplitude, , FR_QK_NUMBER, FR_QF_BODY_SCALE,
            "rear seat displacement in the pitch mode", "seat rear pitch amplitude", "", "1",
            "rear seat displacement in the pitch mode", "")
FR_QUANTITY(seed, , FR_QK_NUMBER, 0,
            "seed of the random road (GSL mt19937)", "seed", "", "1",
            "gsl_rng_mt19937 seed", "")
FR_QUANTITY(shock_course, _m_per_s2, FR_QK_ACCELERATION, 0,
            "road shock, the course's formula", "shock course", "amax", "m/s^2",
            "ks h/ms", "")
FR_QUANTITY(shock_peak_2dof, _m_per_s2, FR_QK_ACCELERATION, 0,
            "largest body acceleration over the step (2-DOF)", "shock peak 2dof", "|zs''| max", "m/s^2",
            "ideal step, with the dampers", "")
FR_QUANTITY(shock_peak_2dof_undamped, _m_per_s2, FR_QK_ACCELERATION, 0,
            "largest body acceleration over the step, undamped", "shock peak 2dof undamped", "|zs''| max", "m/s^2",
            "ideal step, dampers removed", "")
FR_QUANTITY(shock_peak_2dof_undamped_sup, _m_per_s2, FR_QK_ACCELERATION, 0,
            "largest body acceleration over all time, dampers removed", "shock peak 2dof undamped sup", "|zs''| sup", "m/s^2",
            "dampers removed, supremum over all time: 2h w1^2 w2^2/(w2^2-w1^2)", "")
FR_QUANTITY(shock_ride_rate, _m_per_s2, FR_QK_ACCELERATION, 0,
            "road shock kcs h/ms", "shock ride rate", "amax", "m/s^2",
            "kcs h/ms", "")
FR_QUANTITY(shock_window, _s, FR_QK_TIME, 0,
            "time window of the shock peaks: 4 body periods 1/f1 (2-DOF)", "shock window", "4/f1", "s",
            "time window of shock_peak_2dof*: 4 body periods 1/f1 (2-DOF)", "")
FR_QUANTITY(spacing, _m, FR_QK_LENGTH, 0,
            NULL, "spacing", "", "m",
            "spacing", "")
FR_QUANTITY(speed, _m_per_s, FR_QK_SPEED, 0,
            "speed", "speed", "V", "m/s",
            "study speed", "")
FR_QUANTITY(spring_centre_behind_cg_fraction, , FR_QK_NUMBER, FR_QF_BODY_SCALE,
            NULL, "spring centre behind cg fraction", "e/l", "1",
            "e/l (criterion 1 alternative needs >= 0.065)", "")
FR_QUANTITY(spring_centre_behind_cg, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            NULL, "spring centre behind cg", "e", "m",
            "e = alpha - lf", "")
FR_QUANTITY(spring_centre_from_front, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            NULL, "spring centre from front", "\xce\xb1", "m",
            "alpha = kr l/(kf + kr), behind the front axle", "")
FR_QUANTITY(spring_centre_from_rear, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            NULL, "spring centre from rear", "\xce\xb2", "m",
            "beta = kf l/(kf + kr), ahead of the rear axle", "")
FR_QUANTITY(spring_only_own_rms_theta, _rad, FR_QK_ANGLE, 0,
            NULL, "spring only own RMS pitch", "\xce\xb8 RMS", "rad",
            "bump through the spring only", "")
FR_QUANTITY(spring_only_rms_theta_ratio, _rad, FR_QK_ANGLE, 0,
            NULL, "spring only RMS pitch", "\xce\xb8 RMS", "rad",
            "spring only RMS pitch", "")
FR_QUANTITY(spring_rate, _n_per_m, FR_QK_STIFFNESS, 0,
            "spring rate k", "spring rate", "k", "N/m",
            "k", "")
FR_QUANTITY(spring_ratio, , FR_QK_NUMBER, 0,
            "spring ratio kt/ks", "spring ratio", "kt/ks", "1",
            "spring ratio kt/ks", "")
FR_QUANTITY(sprung_freq_damped_2dof, _hz, FR_QK_FREQUENCY, 0,
            "damped body mode (2-DOF): Im(\xce\xbb)/2\xcf\x80", "body displacement freq damped 2dof", "fd", "Hz",
            "body mode of the damped 2-DOF system: Im(lambda)/2pi", "")
FR_QUANTITY(sprung_freq_damped_simple, _hz, FR_QK_FREQUENCY, 0,
            "damped body frequency, tire rigid", "body displacement freq damped simple", "fd", "Hz",
            "course (slide 20): simple fs sqrt(1 - zeta^2)", "slide 20")
FR_QUANTITY(sprung_freq_eigen, _hz, FR_QK_FREQUENCY, 0,
            "body frequency (2-DOF eigenvalue)", "body displacement freq eigen", "f1", "Hz",
            "2-DOF", "")
FR_QUANTITY(sprung_freq_exact, _hz, FR_QK_FREQUENCY, 0,
            "body frequency (2-DOF)", "body displacement freq exact", "fs", "Hz",
            "body frequency (2-DOF)", "")
FR_QUANTITY(sprung_freq, _hz, FR_QK_FREQUENCY, 0,
            "body frequency sqrt(k g/Ws)/2\xcf\x80", "body displacement freq", "fn", "Hz",
            "sqrt(k g/Ws)/2pi", "")
FR_QUANTITY(sprung_freq_intermediate, _hz, FR_QK_FREQUENCY, 0,
            "body frequency, ride rate", "body displacement freq intermediate", "fs", "Hz",
            "body frequency, ride rate", "")
FR_QUANTITY(sprung_freq_simple, _hz, FR_QK_FREQUENCY, 0,
            "body frequency, tire rigid", "body displacement freq simple", "fs", "Hz",
            "sqrt(ks/ms)/2pi", "")
FR_QUANTITY(sprung_freq_undamped_2dof, _hz, FR_QK_FREQUENCY, 0,
            "undamped frequency of the damped body mode: |\xce\xbb|/2\xcf\x80", "body displacement freq undamped 2dof", "f1", "Hz",
            "body mode of the damped 2-DOF system: |lambda|/2pi", "")
FR_QUANTITY(sprung_modal_damping_ratio, , FR_QK_NUMBER, 0,
            NULL, "body displacement modal damping ratio", "\xce\xb6", "1",
            "body mode: -Re(lambda)/|lambda|", "")
FR_QUANTITY(sprung_weight, _n, FR_QK_WEIGHT, 0,
            "sprung weight Ws", "body displacement weight", "Ws", "N",
            "Ws", "")
FR_QUANTITY(static_deflection, _m, FR_QK_LENGTH, 0,
            "static deflection Ws/k", "static deflection", "ds", "m",
            "static deflection Ws/k", "")
FR_QUANTITY(step_peak_time_quarter, _s, FR_QK_TIME, FR_QF_UNLISTED,
            "quarter car: time of the step-response peak", "step peak time quarter", "", "s",
            "time of a step-response peak of the quarter car (peak-times table)", "")
FR_QUANTITY(step_peak_time_half_front, _s, FR_QK_TIME, FR_QF_UNLISTED,
            "half car, c.g. or front: time of the step-response peak", "step peak time half front", "", "s",
            "time of a step-response peak of the half car at the c.g. or the front wheel (peak-times table)", "")
FR_QUANTITY(step_peak_time_half_rear, _s, FR_QK_TIME, FR_QF_UNLISTED,
            "half car rear: time of the step-response peak", "step peak time half rear", "", "s",
            "time of a step-response peak of the half car at the rear wheel (peak-times table)", "")
FR_QUANTITY(step_height, _m, FR_QK_LENGTH, 0,
            "step height", "step height", "h", "m",
            "step height", "")
FR_QUANTITY(tire_damping_ratio, , FR_QK_NUMBER, 0,
            "tire damping ct/cs", "tire damping ratio", "ct/cs", "1",
            "tire damping ct/cs", "")
FR_QUANTITY(unsprung_change, , FR_QK_NUMBER, 0,
            "unsprung weight change, a fraction of the vehicle's", "wheel displacement change", "", "1",
            "change of unsprung weight as a fraction of the vehicle's own (0.5: 50 % heavier)", "")
FR_QUANTITY(unsprung_weight, _n, FR_QK_WEIGHT, 0,
            "unsprung weight Wus", "wheel displacement weight", "Wus", "N",
            "Wus", "")
FR_QUANTITY(weighted_rms_accel, _m_per_s2, FR_QK_ACCELERATION, 0,
            "ISO 2631-1 Wk-weighted RMS acceleration", "weighted RMS body acceleration", "aw", "m/s^2",
            "ISO 2631-1 Wk-weighted RMS acceleration", "")
FR_QUANTITY(wheel_hop, _hz, FR_QK_FREQUENCY, 0,
            NULL, "wheel hop", "fus", "Hz",
            "wheel hop", "")
FR_QUANTITY(wheel_hop_fl, _hz, FR_QK_FREQUENCY, 0,
            NULL, "wheel hop FL", "fus", "Hz",
            "wheel hop FL", "")
FR_QUANTITY(wheel_hop_fr, _hz, FR_QK_FREQUENCY, 0,
            NULL, "wheel hop FR", "fus", "Hz",
            "wheel hop FR", "")
FR_QUANTITY(wheel_hop_front, _hz, FR_QK_FREQUENCY, 0,
            NULL, "wheel hop front", "fus", "Hz",
            "wheel hop front", "")
FR_QUANTITY(wheel_hop_front_rear_antiphase, _hz, FR_QK_FREQUENCY, 0,
            NULL, "wheel hop front rear antiphase", "fus", "Hz",
            "wheel hop front rear antiphase", "")
FR_QUANTITY(wheel_hop_front_rear_in_phase, _hz, FR_QK_FREQUENCY, 0,
            NULL, "wheel hop front rear in phase", "fus", "Hz",
            "wheel hop front rear in phase", "")
FR_QUANTITY(wheel_hop_mixed, _hz, FR_QK_FREQUENCY, 0,
            NULL, "wheel hop mixed", "fus", "Hz",
            "wheel hop mixed", "")
FR_QUANTITY(wheel_hop_rear, _hz, FR_QK_FREQUENCY, 0,
            NULL, "wheel hop rear", "fus", "Hz",
            "wheel hop rear", "")
FR_QUANTITY(wheel_hop_rl, _hz, FR_QK_FREQUENCY, 0,
            NULL, "wheel hop RL", "fus", "Hz",
            "wheel hop RL", "")
FR_QUANTITY(wheel_hop_rr, _hz, FR_QK_FREQUENCY, 0,
            NULL, "wheel hop RR", "fus", "Hz",
            "wheel hop RR", "")
FR_QUANTITY(wheelbase, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            NULL, "wheelbase", "l", "m",
            "drawn wheelbase", "")
FR_QUANTITY(window_residual, , FR_QK_NUMBER, 0,
            "share of an end's transient left when the RMS window ends", "window residual", "", "1",
            "largest share of an end's transient left when the RMS window ends", "")
FR_QUANTITY(window, _s, FR_QK_TIME, 0,
            NULL, "window", "T", "s",
            "RMS window from the front hit", "")
FR_QUANTITY(x_factor, , FR_QK_NUMBER, 0,
            "x-factor", "x factor", "x", "1",
            "x-factor", "")
FR_QUANTITY(x_factor_hop, , FR_QK_NUMBER, 0,
            NULL, "x factor hop", "x", "1",
            "second root of the x-factor quadratic (wheel-hop branch)", "")
/* the axes of exported series */
FR_QUANTITY(frequency, _hz, FR_QK_FREQUENCY, 0,
            "frequency", "frequency", "f", "Hz",
            "frequency of the excitation", "")
FR_QUANTITY(wavenumber, _cycle_per_m, FR_QK_WAVENUMBER, 0,
            "wavenumber", "wavenumber", "n", "cycle/m",
            "road wavenumber, cycles per metre of road", "")
FR_QUANTITY(time, _s, FR_QK_TIME, 0,
            "time", "time", "t", "s",
            "time from the start of the response", "")
FR_QUANTITY(distance, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            "distance along the road", "distance", "x", "m",
            "distance along the road", "")
FR_QUANTITY(distance_behind_front_axle, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            "distance behind the front axle", "distance behind front axle", "x", "m",
            "position along the body, measured back from the front axle", "slide 104")
FR_QUANTITY(elevation, _m, FR_QK_LENGTH, 0,
            "road elevation", "elevation", "z", "m",
            "height of the road under the wheel", "")
FR_QUANTITY(displacement, _m, FR_QK_LENGTH, 0,
            "displacement", "displacement", "z", "m",
            "vertical displacement from the static position", "")
FR_QUANTITY(acceleration, _m_per_s2, FR_QK_ACCELERATION, 0,
            "acceleration", "acceleration", "a", "m/s^2",
            "vertical acceleration", "")
FR_QUANTITY(force, _n, FR_QK_FORCE, 0,
            "force", "force", "F", "N",
            "force on the axle", "slide 66")
FR_QUANTITY(pitch, _rad, FR_QK_ANGLE, 0,
            "pitch angle", "pitch", "\xce\xb8", "rad",
            "pitch angle of the body, nose up positive", "")
FR_QUANTITY(theta, _rad, FR_QK_ANGLE, 0,
            "pitch angle", "pitch", "\xce\xb8", "rad",
            "pitch angle of the body over the bump", "slides 108-110")
FR_QUANTITY(zf_minus_zr, _m, FR_QK_LENGTH, 0,
            "front minus rear displacement", "zf - zr", "zf - zr", "m",
            "front minus rear body displacement over the bump: pitch as Olley plots it",
            "slides 108-110")
FR_QUANTITY(rms_theta, _rad, FR_QK_ANGLE, 0,
            "RMS pitch", "RMS pitch", "\xce\xb8 RMS", "rad",
            "RMS pitch angle over the bump", "")
FR_QUANTITY(ratio_ff_fr, , FR_QK_NUMBER, 0,
            "front/rear frequency ratio", "ff/fr", "ff/fr", "1",
            "front over rear end frequency", "")
FR_QUANTITY(relative_amplitude, , FR_QK_NUMBER, 0,
            "relative amplitude", "relative amplitude", "", "1",
            "displacement relative to the mode's largest body amplitude", "slide 104")
FR_QUANTITY(road_gain, , FR_QK_NUMBER, 0,
            "road gain", "road gain", "zs/zr", "1",
            "body displacement over road displacement", "")
FR_QUANTITY(axle_gain, , FR_QK_NUMBER, 0,
            "axle gain", "axle gain", "ms as/Fus", "1",
            "body acceleration over the force on the axle, times ms", "")
FR_QUANTITY(body_gain, , FR_QK_NUMBER, 0,
            "body gain", "body gain", "ms as/Fs", "1",
            "body acceleration over the force on the body, times ms", "")
FR_QUANTITY(transmissibility, , FR_QK_NUMBER, 0,
            "transmissibility", "transmissibility", "T", "1",
            "output amplitude over input amplitude of the 1-DOF system", "")
FR_QUANTITY(phase, _rad, FR_QK_ANGLE, 0,
            "phase", "phase", "\xcf\x86", "rad",
            "phase of the output behind the input", "")
FR_QUANTITY(road_phase, _rad, FR_QK_ANGLE, 0,
            "road phase", "road phase", "\xcf\x86", "rad",
            "phase of the body behind the road", "")
FR_QUANTITY(axle_phase, _rad, FR_QK_ANGLE, 0,
            "axle phase", "axle phase", "\xcf\x86", "rad",
            "phase of the wheel behind the road", "")
FR_QUANTITY(body_phase, _rad, FR_QK_ANGLE, 0,
            "body phase", "body phase", "\xcf\x86", "rad",
            "phase of the body behind the wheel", "")
FR_QUANTITY(elevation_psd, _m3, FR_QK_ELEVATION_PSD, 0,
            "elevation PSD", "elevation PSD", "Gd", "m^3",
            "power spectral density of the road elevation over wavenumber", "ISO 8608")
FR_QUANTITY(sprung_accel_psd, _m2_per_s3, FR_QK_ACCEL_PSD, 0,
            "body acceleration PSD", "body acceleration PSD", "", "(m/s^2)^2/Hz",
            "power spectral density of the body acceleration", "slides 51-52")
FR_QUANTITY(road_accel_psd, _m2_per_s3, FR_QK_ACCEL_PSD, 0,
            "road input acceleration PSD", "road acceleration PSD", "", "(m/s^2)^2/Hz",
            "power spectral density of the road input acceleration at the speed", "")
/* ---- what the columns and rows of the figures' tables are ---- */
FR_QUANTITY(frequency, _cpm, FR_QK_CPM, 0,
            "frequency in cycles per minute", "frequency", "f", "cpm",
            "the frequency beside it in Hz, times 60", "")
FR_QUANTITY(road_accel_top_octave_share, , FR_QK_NUMBER, 0,
            "top-octave share of the road input", "top-octave share", "", "1",
            "share of the road input mean square in the band's top octave", "")
FR_QUANTITY(sprung_to_road_rms_ratio, , FR_QK_NUMBER, 0,
            "sprung/road RMS ratio", "sprung/road RMS ratio", "zs''/zr''", "1",
            "RMS body acceleration over RMS road input acceleration (not a transmissibility)", "")
FR_QUANTITY(static_deflection_total, _m, FR_QK_LENGTH, 0,
            "static deflection with tire ms g/RR", "static deflection with tire", "ds", "m",
            "ms g/RR, RR the ride rate of spring and tire in series", "")
FR_QUANTITY(damper, _n_s_per_m, FR_QK_DAMPING, 0,
            "damper cs", "damper", "cs", "N*s/m",
            "the damper's rate at the wheel", "")
FR_QUANTITY(damper_series, _n_s_per_m, FR_QK_DAMPING, 0,
            "dampers in series", "dampers in series", "cs ct/(cs + ct)", "N*s/m",
            "cs ct/(cs + ct): damper and tire damper in series (sprung)", "")
FR_QUANTITY(damper_parallel, _n_s_per_m, FR_QK_DAMPING, 0,
            "dampers in parallel", "dampers in parallel", "cs + ct", "N*s/m",
            "cs + ct: damper and tire damper in parallel (unsprung)", "")
FR_QUANTITY(body_period_damped_2dof, _s, FR_QK_TIME, 0,
            "body period of the damped 2-DOF mode 1/fd", "body period damped 2dof", "1/fd", "s",
            "1/fd, fd = Im(lambda)/2pi of the damped body mode", "")
FR_QUANTITY(shock_peak_time, _s, FR_QK_TIME, 0,
            "time of the 2-DOF peak", "shock peak time", "t", "s",
            "time of the largest body acceleration after the step", "")
FR_QUANTITY(mode_freq_damped, _hz, FR_QK_FREQUENCY, 0,
            "damped frequency Im(\xce\xbb)/2\xcf\x80", "damped frequency", "fd", "Hz",
            "Im(lambda)/2pi of a mode's eigenvalue", "")
FR_QUANTITY(mode_freq_undamped, _hz, FR_QK_FREQUENCY, 0,
            "undamped frequency |\xce\xbb|/2\xcf\x80", "undamped frequency", "fn", "Hz",
            "|lambda|/2pi of a mode's eigenvalue (the undamped natural frequency)", "")
FR_QUANTITY(modal_damping_ratio, , FR_QK_NUMBER, 0,
            "modal damping ratio \xce\xb6", "modal damping ratio", "\xce\xb6", "1",
            "-Re(lambda)/|lambda| of a mode's eigenvalue", "")
FR_QUANTITY(eigen_real_part, _per_s, FR_QK_PER_S, 0,
            "real part Re(\xce\xbb)", "real part", "Re(\xce\xbb)", "1/s",
            "the decay rate of a mode (negative: it decays)", "")
FR_QUANTITY(modal_energy_share, , FR_QK_NUMBER, 0,
            "share of a mode's energy", "energy share", "", "1",
            "the share of a mode's kinetic energy in one coordinate", "")
FR_QUANTITY(design_weight_for_freq, _n, FR_QK_WEIGHT, 0,
            "sprung weight for the design frequency", "design weight for freq", "Ws", "N",
            "g ks/(2 pi f)^2 at design_freq", "")
FR_QUANTITY(design_weight_for_deflection, _n, FR_QK_WEIGHT, 0,
            "sprung weight for the design static deflection", "design weight for deflection",
            "Ws", "N", "ks d at design_static_deflection", "")
FR_QUANTITY(unsprung_change, _pct, FR_QK_PERCENT, 0,
            "change of unsprung weight", "Wus change", "chg", "%",
            "change of unsprung weight in per cent", "")
FR_QUANTITY(contact_period, _s, FR_QK_TIME, 0,
            "body period T = 1/fn", "body period", "T", "s",
            "1/fn, fn = sqrt(k g/Ws)/2pi", "")
FR_QUANTITY(node_product, _m2, FR_QK_AREA, 0,
            "product of the nodes X1 X2 = -K\xc2\xb2", "node product", "X1 X2", "m^2",
            "X1 X2, which is -K^2 for the two modes of the pitch plane", "")
FR_QUANTITY(olley_criterion_value, , FR_QK_NUMBER, 0,
            "the vehicle's value of an Olley criterion", "criterion value", "", "1",
            "the ratio an Olley criterion tests", "")
FR_QUANTITY(olley_criterion_limit, , FR_QK_NUMBER, 0,
            "the limit of an Olley criterion", "criterion limit", "", "1",
            "the ratio an Olley criterion allows", "")
FR_QUANTITY(step_sprung_max, _m, FR_QK_LENGTH, 0,
            "peak body displacement (c.g.)", "body displacement max", "zs", "m",
            "the largest body displacement after the step", "")
FR_QUANTITY(step_unsprung_max, _m, FR_QK_LENGTH, 0,
            "peak wheel displacement", "wheel displacement max", "zus", "m",
            "the largest wheel displacement after the step", "")
FR_QUANTITY(step_accel_max, _m_per_s2, FR_QK_ACCELERATION, 0,
            "body acceleration max", "body acceleration max", "zs'' max", "m/s^2",
            "the largest body acceleration after the step", "")
FR_QUANTITY(step_accel_min, _m_per_s2, FR_QK_ACCELERATION, 0,
            "body acceleration min", "body acceleration min", "zs'' min", "m/s^2",
            "the most negative body acceleration after the step", "")
FR_QUANTITY(step_travel_max, _m, FR_QK_LENGTH, 0,
            "suspension travel max", "suspension travel max", "zs - zus max", "m",
            "the largest suspension compression after the step", "")
FR_QUANTITY(step_travel_min, _m, FR_QK_LENGTH, 0,
            "suspension travel min", "suspension travel min", "zs - zus min", "m",
            "the largest suspension extension after the step (negative)", "")
FR_QUANTITY(step_wheel_deflection_max, _m, FR_QK_LENGTH, 0,
            "wheel deflection max", "wheel deflection max", "zus - zr max", "m",
            "the largest tire deflection after the step", "")
FR_QUANTITY(step_wheel_deflection_min, _m, FR_QK_LENGTH, 0,
            "wheel deflection min", "wheel deflection min", "zus - zr min", "m",
            "the smallest tire deflection after the step", "")
FR_QUANTITY(step_tire_load_max, _n, FR_QK_FORCE, 0,
            "dynamic tire load max", "dynamic tire load max", "Ft max", "N",
            "the largest dynamic tire load after the step", "")
FR_QUANTITY(step_tire_load_min, _n, FR_QK_FORCE, 0,
            "dynamic tire load min", "dynamic tire load min", "Ft min", "N",
            "the most negative dynamic tire load after the step", "")
FR_QUANTITY(step_tire_force_min, _n, FR_QK_FORCE, 0,
            "lowest tire force", "lowest tire force", "Ft min", "N",
            "static + dynamic tire force at its lowest; < 0: lift-off", "")
FR_QUANTITY(rms_window_end, _s, FR_QK_TIME, 0,
            "RMS window end", "RMS window end", "t", "s",
            "the end of the window the RMS body acceleration is taken over (from 0 s)", "")
FR_QUANTITY(node, _m, FR_QK_LENGTH, FR_QF_BODY_SCALE,
            "node of a principal mode (+ ahead of the c.g.)", "node", "X", "m",
            "where a principal mode of the pitch plane does not move", "")
FR_QUANTITY(step_lift_off, _s, FR_QK_TIME, 0,
            "wheel lift-off", "wheel lift-off", "t", "s",
            "the first time the tire force falls below 0 after the step (none: it stays on the road)", "")
