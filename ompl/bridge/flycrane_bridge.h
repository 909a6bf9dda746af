/* C interface of ompl/bridge (src/lib.rs says what each call does).
 * A configuration is nine doubles x, y, z, phi, theta, sigma, a16, a23, a45 (m, rad). */
#ifndef FLYCRANE_BRIDGE_H
#define FLYCRANE_BRIDGE_H
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif
typedef struct FcScene FcScene;
const char *fc_last_error(void);
FcScene *fc_scene_load(const char *path);
void fc_free(FcScene *h);
int fc_name(const FcScene *h, char *out, size_t len);
int fc_bounds(const FcScene *h, double out[13]);
int fc_start(const FcScene *h, double out[9]);
int fc_goal(const FcScene *h, double out[9]);
int fc_planner_settings(const FcScene *h, double out[4]);
int fc_valid(const FcScene *h, const double q[9]);
double fc_cost(const FcScene *h, const double q[9]);
double fc_distance(const FcScene *h, const double a[9], const double b[9]);
int fc_rotation(const double q[9], double out[9]);
int fc_path_metrics(const FcScene *h, const double *states, size_t n, double out[5]);
int fc_first_invalid(const FcScene *h, const double *states, size_t n, double out[9]);
#ifdef __cplusplus
}
#endif
#endif
