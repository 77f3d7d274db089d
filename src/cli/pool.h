/* pool.h (internal to src/cli/): running independent jobs (study cells, animation frames) on
 * several threads.
 *
 * nb_cli_pool_run calls job(user, i) once for each i in [0, n) from `workers` threads (at
 * least 1, at most n), handing out indices in increasing order, and returns when all are
 * done. A job's result depends on its index only, so the outcome does not depend on the
 * number of workers; jobs must not share mutable state without their own lock (the
 * `lock` given to them serialises printing and progress). Once a job returns non-zero no
 * further indices are started; the return value is the result of the lowest index that
 * failed, or 0.
 */
#ifndef NB_CLI_POOL_H
#define NB_CLI_POOL_H

#include <pthread.h>

struct nb_cli_pool {
	pthread_mutex_t lock; /* for the jobs: held while printing or updating shared counts */
};

typedef int (*nb_cli_job_fn)(void *user, int index, struct nb_cli_pool *pool);

int nb_cli_pool_run(int n, int workers, nb_cli_job_fn job, void *user);

/* The number of cores this process may use (at least 1). */
int nb_cli_cores(void);

#endif
