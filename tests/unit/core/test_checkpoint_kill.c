/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A save killed half-way leaves a loadable checkpoint: a child process saves a chain of
 * 2000 sheets (300 kB) to one path over and over, stepping between saves; the parent kills it
 * with SIGKILL at a random moment, many times, and each time loads the file and finds a
 * checkpoint that is one of the child's (its step count between the first and the last one
 * the child could have reached). Temporary files a killed save left beside it are counted:
 * they show that kills did land inside saves.
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#ifndef _DEFAULT_SOURCE
#define _DEFAULT_SOURCE /* mkdtemp, usleep */
#endif

#include <dirent.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define ROUNDS 25

static qf_chain *big_chain(void)
{
    qf_chain_config cfg;
    assert_int_equal(qf_chain_config_init(&cfg), QF_OK);
    assert_int_equal(qf_chain_config_set_string(&cfg, "units", "reduced"), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "layers", 2000), QF_OK);
    qf_chain *c = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_chain_create(&cfg, &c, msg, sizeof msg), QF_OK, msg);
    return c;
}

/* Removes the temporary files a killed save left in dir; returns how many there were. */
static int remove_leftovers(const char *dir, const char *name)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    int found = 0;
    struct dirent *e;
    char path[4096];
    while ((e = readdir(d)) != NULL) {
        if (strncmp(e->d_name, name, strlen(name)) != 0 || strcmp(e->d_name, name) == 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        assert_int_equal(unlink(path), 0);
        found++;
    }
    closedir(d);
    return found;
}

static void test_killed_saves_leave_a_checkpoint(void **state)
{
    (void)state;
    char dir[] = "checkpoint-kill-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[64];
    snprintf(path, sizeof path, "%s/run.qfck", dir);
    qf_chain *c = big_chain();
    assert_status(qf_chain_save_file(c, path), QF_OK, qf_chain_last_error(c));
    srand(12345);
    int mid_save = 0;
    uint64_t last_step = 0;
    for (int round = 0; round < ROUNDS; round++) {
        fflush(NULL);
        pid_t child = fork();
        assert_true(child >= 0);
        if (child == 0) {
            for (;;) { /* the checkpointing run: a save, a step */
                if (qf_chain_save_file(c, path) != QF_OK || qf_chain_step(c, 1) != QF_OK)
                    _exit(3);
            }
        }
        usleep((useconds_t)(1000 + rand() % 40000));
        assert_int_equal(kill(child, SIGKILL), 0);
        int status = 0;
        assert_int_equal(waitpid(child, &status, 0), child);
        assert_true(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
        mid_save += remove_leftovers(dir, "run.qfck") > 0;
        qf_chain *loaded = NULL;
        char msg[QF_ERROR_MESSAGE_SIZE] = "";
        assert_status(qf_chain_load_file(path, &loaded, msg, sizeof msg), QF_OK, msg);
        qf_observation o = {.struct_size = sizeof o};
        assert_int_equal(qf_chain_observe(loaded, &o), QF_OK);
        /* each child starts from the parent's step count, so any checkpoint of its is at
         * or past the step of the last one found */
        assert_true(o.step >= last_step);
        last_step = o.step;
        qf_chain_destroy(loaded);
        /* the next child goes on from the checkpoint found: the parent takes its state */
        qf_chain_destroy(c);
        assert_status(qf_chain_load_file(path, &c, msg, sizeof msg), QF_OK, msg);
    }
    qf_chain_destroy(c);
    print_message("# %d of %d kills landed inside a save; last checkpoint at step %llu\n",
                  mid_save, ROUNDS, (unsigned long long)last_step);
    assert_true(mid_save > 0);
    assert_int_equal(unlink(path), 0);
    assert_int_equal(rmdir(dir), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_killed_saves_leave_a_checkpoint),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
