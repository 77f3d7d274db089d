/* pool.c: a fixed set of threads taking job indices from a shared counter (pool.h). */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */
#include <limits.h>
#include <pthread.h>
#include <sched.h>
#include <stdlib.h>
#include <unistd.h>

#include "cli/pool.h"

struct run {
	struct nb_cli_pool pool;
	nb_cli_job_fn job;
	void *user;
	int n;
	int next;       /* the next index to start; under pool.lock */
	int failed_at;  /* lowest failed index, INT_MAX if none; under pool.lock */
	int failed_status;
};

static void *worker(void *arg)
{
	struct run *r = arg;
	for (;;) {
		pthread_mutex_lock(&r->pool.lock);
		int i = r->failed_at == INT_MAX && r->next < r->n ? r->next++ : -1;
		pthread_mutex_unlock(&r->pool.lock);
		if (i < 0)
			return NULL;
		int status = r->job(r->user, i, &r->pool);
		if (status != 0) {
			pthread_mutex_lock(&r->pool.lock);
			if (i < r->failed_at) {
				r->failed_at = i;
				r->failed_status = status;
			}
			pthread_mutex_unlock(&r->pool.lock);
		}
	}
}

int nb_cli_pool_run(int n, int workers, nb_cli_job_fn job, void *user)
{
	struct run r = { .job = job, .user = user, .n = n, .failed_at = INT_MAX };
	if (n <= 0)
		return 0;
	pthread_mutex_init(&r.pool.lock, NULL);
	if (workers > n)
		workers = n;
	if (workers < 1)
		workers = 1;
	pthread_t *t = workers > 1 ? calloc((size_t)workers - 1, sizeof *t) : NULL;
	int started = 0;
	for (int k = 0; t && k < workers - 1; k++, started++)
		if (pthread_create(&t[k], NULL, worker, &r) != 0)
			break;
	worker(&r); /* this thread is a worker too, so no thread at all still makes progress */
	for (int k = 0; k < started; k++)
		pthread_join(t[k], NULL);
	free(t);
	pthread_mutex_destroy(&r.pool.lock);
	return r.failed_at == INT_MAX ? 0 : r.failed_status;
}

int nb_cli_cores(void)
{
	cpu_set_t set;
	if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
		return CPU_COUNT(&set);
	long n = sysconf(_SC_NPROCESSORS_ONLN);
	return n > 0 ? (int)n : 1;
}
