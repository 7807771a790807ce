/* libvtc internals (speed.c): the vehicle's speed along the track -- a
 * table of track position and speed, the speed squared linear in x between
 * its rows (a constant acceleration per interval), the end speeds held
 * outside -- turned into the motion of wheelset 1 in time.  Not
 * installed. */
#ifndef VTC_VTCI_SPEED_H
#define VTC_VTCI_SPEED_H

#include <stddef.h>

/* The motion from t = 0 as pieces of constant acceleration: piece k starts
 * at time t[k], distance s[k] (from the start), speed v[k] and has the
 * acceleration a[k]; the last piece lasts for ever (a = 0; v = 0 when the
 * vehicle has stopped).  Neighbouring pieces of the same speed and no
 * acceleration are one piece, so that a constant table is one piece with
 * t = s = 0: distance v t, the operations of a constant speed. */
typedef struct vtci_speed {
    size_t n; /* pieces; 0 = no table (the constant params.speed_m_s) */
    double *t, *s, *v, *a;
    double stop_s; /* distance at which the vehicle stops, HUGE_VAL if never */
    double stop_t; /* time at which it stops, HUGE_VAL if never */
} vtci_speed;

/* Build sp from the table (x strictly increasing, v >= 0, finite, n >= 2)
 * for a start at track position x0.  VTC_EINVAL (NULL, n < 2),
 * VTC_ENONFINITE, VTC_ERANGE (x not increasing, v < 0, v = 0 at x0: *bad
 * is the offending row, n for the start), VTC_ENOMEM.  sp is replaced
 * only on success. */
int vtci_speed_build(vtci_speed *sp, const double *x, const double *v, size_t n, double x0,
                     size_t *bad);
void vtci_speed_free(vtci_speed *sp);
/* Distance travelled, speed and acceleration at time t >= 0 (any output
 * may be NULL). */
void vtci_speed_eval(const vtci_speed *sp, double t, double *dist, double *v, double *a);
/* Time at which the distance travelled reaches d (HUGE_VAL: never). */
double vtci_speed_time(const vtci_speed *sp, double d);

#endif
