/*
 * hand.h -- the benchmark's hand-written models: plain C right-hand sides
 * (and the chain's band Jacobian) of bench/models/suspension_road.yaml and
 * of bench/gen_chain.c's chain, for bench.c and hand_suspension.c; and the
 * hybrid models (bench/models/ball.yaml, saturated_oscillator.yaml,
 * models/quarter_car.yaml) with their zero-crossing functions and what
 * the blocks do at a root.
 */
#ifndef BENCH_HAND_H
#define BENCH_HAND_H

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>

#define PI 3.14159265358979323846 /* as engine/expr.c's constant pi */

/* The suspension of bench/models/suspension_road.yaml.  Every coefficient
   is computed as the gain's expression is, left to right. */
typedef struct {
    double inv_m, inv_J;               /* gains 1/m, 1/J                     */
    double A, w, Aw;                   /* road amplitude, frequency, A*w     */
    double k1, k2, c1, c2;             /* road gains of the bounce equation  */
    double f_damping, f_damping_pitch; /* bounce equation: x', theta' gains  */
    double f_stiffness, f_stiffness_pitch; /* and x, theta gains             */
    double m_damping, m_stiffness;     /* pitch equation: theta', theta      */
    double m_road_front, m_road_rear;  /* pitch equation: road heights       */
    double m_road_front_rate, m_road_rear_rate; /* and road rates            */
} suspension;

suspension suspension_make(void);
/* State [x', x, theta', theta]; user: a suspension. */
int suspension_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user);

/* The chain of bench/gen_chain.c: state [v1, x1, v2, x2, ...]. */
typedef struct {
    long n;                            /* masses                             */
    double inv_m, k, c, F0, w;         /* gains 1/m, k, c; the force sine    */
} chain;

int chain_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user);
/* Its Jacobian into a band matrix of upper bandwidth 3 and lower 2. */
int chain_band_jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user,
                        N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);
#define CHAIN_UPPER 3
#define CHAIN_LOWER 2

/* ---- Hybrid models: root functions and what happens at a root ---- */

/* A root handler: what the blocks do at a root CVODE returned (found as
   CVodeGetRootInfo gives it) at time t to the state y in place; 1 if it
   changed a state or a mode, so that the solver must restart. */
typedef int hand_root_fn(void *user, double t, double *y, const int *found);

/* The bouncing ball of bench/models/ball.yaml: state [v, x], one root
   function x (falling), reset v := -e v there. */
typedef struct {
    double g, e;                       /* gravity's value (-9.81), restitution */
} ball;

int ball_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user);
int ball_roots(sunrealtype t, N_Vector y, sunrealtype *g, void *user);
int ball_root(void *user, double t, double *y, const int *found);

/* The saturated oscillator of bench/models/saturated_oscillator.yaml:
   state [v, x]; the saturation's mode (-1, 0, +1) and its two functions
   u - upper, u - lower, as blocks/saturation.c has them. */
typedef struct {
    double F, w, inv_m, k, c;          /* force amplitude, frequency; gains  */
    int mode;                          /* the saturation's: changes in a run */
} saturated;

int saturated_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user);
int saturated_roots(sunrealtype t, N_Vector y, sunrealtype *g, void *user);
void saturated_start(void *user);      /* the mode at the start: inside */
int saturated_root(void *user, double t, double *y, const int *found);

/* The quarter car of models/quarter_car.yaml: state [vs, zs, vu, zu]; the
   road fcn's two conditions, the tyre's max(0, ...) and the bump stop's
   dead zone, with the five functions the blocks give CVODE (road: t -
   t_bump, t - bump_end; tyre: 0 - its argument; stop: u - end, u - start)
   and their modes, as blocks/fcn.c's programs and dead_zone.c have them. */
enum { QC_ON_BUMP, QC_BEFORE_END, QC_CONTACT, QC_STOP, QC_MODES };
typedef struct {
    double ms, mu, ks, cs, kt, kb;     /* masses, springs, damper            */
    double gap, rebound_gap;           /* the dead zone: end, -start         */
    double h, L, V, t_bump, bump_end;  /* the road; bump_end = t_bump + L/V  */
    double preload, inv_ms;            /* (ms + mu) g, and the gain 1/ms     */
    int mode[QC_MODES];                /* the switches' modes: change in a run */
} quarter_car;

int quarter_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user);
int quarter_roots(sunrealtype t, N_Vector y, sunrealtype *g, void *user);
void quarter_start(void *user);        /* before the bump, in contact, stop open */
int quarter_root(void *user, double t, double *y, const int *found);

#endif
