/*
 * layout_probe.c -- prints the layout of adem's public structs and the
 * values of the header constants that the Python package mirrors
 * (python/adem/_lib.py), so that tests/test_layout.py can compare them
 * with what ctypes was told.  Built by python/meson.build against the
 * same headers as the library.
 *
 * Output, one item a line:
 *     size STRUCT BYTES
 *     field STRUCT.FIELD OFFSET
 *     const NAME VALUE
 */
#include <stddef.h>
#include <stdio.h>

#include <adem/adem.h>

#define SIZE(s) printf("size %s %zu\n", #s, sizeof(s))
#define FIELD(s, f) printf("field %s.%s %zu\n", #s, #f, offsetof(s, f))
#define CONST_D(c) printf("const %s %.17g\n", #c, (double)(c))
#define CONST_I(c) printf("const %s %lld\n", #c, (long long)(c))

int main(void)
{
  SIZE(adem_error);
  FIELD(adem_error, status); FIELD(adem_error, message);
  FIELD(adem_error, field); FIELD(adem_error, rule); FIELD(adem_error, allowed);

  SIZE(adem_material);
  FIELD(adem_material, E); FIELD(adem_material, nu); FIELD(adem_material, rho);

  SIZE(adem_model);
  FIELD(adem_model, w); FIELD(adem_model, mu_f); FIELD(adem_model, theta_crit);
  FIELD(adem_model, alpha_n); FIELD(adem_model, break_rule);
  FIELD(adem_model, rolling_radius);

  SIZE(adem_pair);
  FIELD(adem_pair, R); FIELD(adem_pair, m_eff); FIELD(adem_pair, E_eff);
  FIELD(adem_pair, G_eff); FIELD(adem_pair, w); FIELD(adem_pair, F_c);
  FIELD(adem_pair, a0); FIELD(adem_pair, delta_c);

  SIZE(adem_jkr_table_info);
  FIELD(adem_jkr_table_info, n); FIELD(adem_jkr_table_info, d_min);
  FIELD(adem_jkr_table_info, d_max); FIELD(adem_jkr_table_info, max_error_F);
  FIELD(adem_jkr_table_info, max_error_x);

  SIZE(adem_normal);
  FIELD(adem_normal, in_contact); FIELD(adem_normal, a); FIELD(adem_normal, F_ne);
  FIELD(adem_normal, eta_n); FIELD(adem_normal, F_nd); FIELD(adem_normal, F_n);

  SIZE(adem_contact_geom);
  FIELD(adem_contact_geom, n); FIELD(adem_contact_geom, delta);
  FIELD(adem_contact_geom, r_i); FIELD(adem_contact_geom, r_j);
  FIELD(adem_contact_geom, v_rel); FIELD(adem_contact_geom, omega_rel);

  SIZE(adem_contact_history);
  FIELD(adem_contact_history, in_contact); FIELD(adem_contact_history, delta_t);
  FIELD(adem_contact_history, xi); FIELD(adem_contact_history, phi_t);

  SIZE(adem_slide);
  FIELD(adem_slide, F); FIELD(adem_slide, T_i); FIELD(adem_slide, T_j);
  FIELD(adem_slide, F_crit); FIELD(adem_slide, k_t); FIELD(adem_slide, slipped);
  FIELD(adem_slide, E_spring); FIELD(adem_slide, E_slip);

  SIZE(adem_twist);
  FIELD(adem_twist, M); FIELD(adem_twist, T_i); FIELD(adem_twist, T_j);
  FIELD(adem_twist, M_crit); FIELD(adem_twist, k_Q); FIELD(adem_twist, slipped);
  FIELD(adem_twist, E_spring); FIELD(adem_twist, E_slip);

  SIZE(adem_roll);
  FIELD(adem_roll, T_i); FIELD(adem_roll, T_j); FIELD(adem_roll, k_r);
  FIELD(adem_roll, xi_crit); FIELD(adem_roll, slipped);
  FIELD(adem_roll, E_spring); FIELD(adem_roll, E_slip);

  SIZE(adem_contact_force);
  FIELD(adem_contact_force, F_i); FIELD(adem_contact_force, T_i);
  FIELD(adem_contact_force, T_j); FIELD(adem_contact_force, normal);
  FIELD(adem_contact_force, slide); FIELD(adem_contact_force, roll);
  FIELD(adem_contact_force, twist);

  SIZE(adem_world_def);
  FIELD(adem_world_def, L_x); FIELD(adem_world_def, L_y);
  FIELD(adem_world_def, wall); FIELD(adem_world_def, z_wall);
  FIELD(adem_world_def, gravity); FIELD(adem_world_def, material);
  FIELD(adem_world_def, wall_material); FIELD(adem_world_def, wall_w);
  FIELD(adem_world_def, model); FIELD(adem_world_def, r_min);
  FIELD(adem_world_def, r_max); FIELD(adem_world_def, U0);
  FIELD(adem_world_def, dt); FIELD(adem_world_def, skin);
  FIELD(adem_world_def, unchecked_dt); FIELD(adem_world_def, threads);
  FIELD(adem_world_def, sleep); FIELD(adem_world_def, sleep_speed);
  FIELD(adem_world_def, sleep_force); FIELD(adem_world_def, sleep_window);

  SIZE(adem_world_view);
  FIELD(adem_world_view, n); FIELD(adem_world_view, x); FIELD(adem_world_view, v);
  FIELD(adem_world_view, omega); FIELD(adem_world_view, force);
  FIELD(adem_world_view, torque); FIELD(adem_world_view, r);
  FIELD(adem_world_view, m);

  SIZE(adem_world_contact);
  FIELD(adem_world_contact, i); FIELD(adem_world_contact, j);
  FIELD(adem_world_contact, delta); FIELD(adem_world_contact, F_n);
  FIELD(adem_world_contact, history);

  SIZE(adem_world_stats);
  FIELD(adem_world_stats, contacts); FIELD(adem_world_stats, wall_contacts);
  FIELD(adem_world_stats, made); FIELD(adem_world_stats, broken);
  FIELD(adem_world_stats, slips); FIELD(adem_world_stats, rebuilds);
  FIELD(adem_world_stats, pairs);

  SIZE(adem_world_energy);
  FIELD(adem_world_energy, kinetic_trans); FIELD(adem_world_energy, kinetic_rot);
  FIELD(adem_world_energy, potential); FIELD(adem_world_energy, elastic_normal);
  FIELD(adem_world_energy, elastic_tangential);
  FIELD(adem_world_energy, dissipated_damping);
  FIELD(adem_world_energy, dissipated_sliding);
  FIELD(adem_world_energy, dissipated_rolling);
  FIELD(adem_world_energy, dissipated_twisting);
  FIELD(adem_world_energy, dissipated_make_break);
  FIELD(adem_world_energy, frozen); FIELD(adem_world_energy, removed);
  FIELD(adem_world_energy, total);

  SIZE(adem_deposit_def);
  FIELD(adem_deposit_def, N); FIELD(adem_deposit_def, r_p);
  FIELD(adem_deposit_def, U0); FIELD(adem_deposit_def, H);
  FIELD(adem_deposit_def, release_interval); FIELD(adem_deposit_def, top_gap);
  FIELD(adem_deposit_def, rest_window);
  FIELD(adem_deposit_def, rest_energy_fraction);
  FIELD(adem_deposit_def, rest_in_flight); FIELD(adem_deposit_def, time_limit);
  FIELD(adem_deposit_def, rebound); FIELD(adem_deposit_def, seed);
  FIELD(adem_deposit_def, restructure);

  SIZE(adem_deposit_progress);
  FIELD(adem_deposit_progress, released); FIELD(adem_deposit_progress, left);
  FIELD(adem_deposit_progress, rereleased);
  FIELD(adem_deposit_progress, reflected);
  FIELD(adem_deposit_progress, z_in_moves);
  FIELD(adem_deposit_progress, redraws);
  FIELD(adem_deposit_progress, in_flight); FIELD(adem_deposit_progress, z_in);
  FIELD(adem_deposit_progress, bed_top); FIELD(adem_deposit_progress, time);
  FIELD(adem_deposit_progress, last_event_time);
  FIELD(adem_deposit_progress, steps_flight);
  FIELD(adem_deposit_progress, steps_bed_stepped);
  FIELD(adem_deposit_progress, steps_bed_asleep);
  FIELD(adem_deposit_progress, end);

  SIZE(adem_packing_box);
  FIELD(adem_packing_box, L_x); FIELD(adem_packing_box, L_y);
  FIELD(adem_packing_box, z_wall);

  SIZE(adem_packing_slab);
  FIELD(adem_packing_slab, z_lo); FIELD(adem_packing_slab, z_hi);

  SIZE(adem_packing_contacts);
  FIELD(adem_packing_contacts, n_contacts); FIELD(adem_packing_contacts, i);
  FIELD(adem_packing_contacts, j); FIELD(adem_packing_contacts, F_n);

  SIZE(adem_packing_coordination_stats);
  FIELD(adem_packing_coordination_stats, Z);
  FIELD(adem_packing_coordination_stats, n_in_slab);
  FIELD(adem_packing_coordination_stats, Z_max);
  FIELD(adem_packing_coordination_stats, n_pairs);
  FIELD(adem_packing_coordination_stats, n_wall);

  /* Constants (mirrored as _lib.NAME without the ADEM_ prefix). */
  CONST_I(ADEM_ERROR_MESSAGE_SIZE);
  CONST_I(ADEM_OK); CONST_I(ADEM_EINVAL); CONST_I(ADEM_EDOM);
  CONST_I(ADEM_ENOMEM); CONST_I(ADEM_EIO); CONST_I(ADEM_EFORMAT);
  CONST_I(ADEM_EUNSTABLE);
  CONST_I(ADEM_BREAK_DISPLACEMENT); CONST_I(ADEM_BREAK_LOAD);
  CONST_I(ADEM_ROLLING_R_EFFECTIVE); CONST_I(ADEM_ROLLING_R_SPHERE);
  CONST_I(ADEM_REBOUND_REMOVE); CONST_I(ADEM_REBOUND_RERELEASE);
  CONST_I(ADEM_REBOUND_LID);
  CONST_I(ADEM_RESTRUCTURE_DYNAMICS); CONST_I(ADEM_RESTRUCTURE_NONE);
  CONST_I(ADEM_DEPOSIT_RUNNING); CONST_I(ADEM_DEPOSIT_AT_REST_QUIET);
  CONST_I(ADEM_DEPOSIT_AT_REST_ENERGY); CONST_I(ADEM_DEPOSIT_TIME_LIMIT);
  CONST_I(ADEM_DEPOSIT_PLACED);
  CONST_D(ADEM_JKR_X_SEPARATION); CONST_D(ADEM_JKR_X_MAX_TENSION);
  CONST_D(ADEM_JKR_X_FIRST_TOUCH); CONST_D(ADEM_JKR_D_MAX_TENSION);
  CONST_D(ADEM_JKR_D_ZERO_LOAD);
  CONST_I(ADEM_JKR_TABLE_DEFAULT_N); CONST_D(ADEM_JKR_TABLE_DEFAULT_D_MAX);
  CONST_I(ADEM_INTEGRATE_STEPS_PER_CONTACT);
  CONST_I(ADEM_INTEGRATE_MIN_STEPS_PER_CONTACT);
  CONST_D(ADEM_PACKING_SLAB_BOTTOM_RADII);
  CONST_D(ADEM_PACKING_SLAB_TOP_QUANTILE);
  CONST_I(ADEM_PACKING_SLAB_MIN_PARTICLES);
  printf("const SIZE_MAX %llu\n", (unsigned long long)ADEM_WORLD_WALL);
  return 0;
}
