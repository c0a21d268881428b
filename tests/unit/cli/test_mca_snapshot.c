/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The snapshot calls a running command makes (tools/quasifluid/mca_snapshot.h), compiled from
 * the program's sources: the file-name pattern of a series, the FILE forms of the XYZ and VTK
 * writers (their first lines, the automaton count), and failures that must be reported: a
 * full device, a directory that is not there (no file left behind), a NULL stream. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mca_snapshot.h"
#include "qf_test.h"
#include "quasifluid/qf_mca.h"

static void test_pattern(void **state)
{
    (void)state;
    char path[32], msg[256];
    assert_int_equal(mca_snapshot_path("snap_######.xyz", 250, path, sizeof path, msg, sizeof msg), 0);
    assert_string_equal(path, "snap_000250.xyz");
    /* a number longer than the run is written whole */
    assert_int_equal(mca_snapshot_path("d/#.vtk", 1234567, path, sizeof path, msg, sizeof msg), 0);
    assert_string_equal(path, "d/1234567.vtk");
    assert_int_equal(mca_snapshot_path("#", 0, path, sizeof path, msg, sizeof msg), 0);
    assert_string_equal(path, "0");
    assert_int_equal(mca_snapshot_path("snap.xyz", 1, path, sizeof path, msg, sizeof msg), 1);
    assert_non_null(strstr(msg, "'snap.xyz' has no '#'"));
    assert_int_equal(mca_snapshot_path("a#b#.xyz", 1, path, sizeof path, msg, sizeof msg), 1);
    assert_non_null(strstr(msg, "two runs of '#'"));
    assert_int_equal(mca_snapshot_path("a_very_long_directory_name/snap_####.xyz", 1, path,
                                       sizeof path, msg, sizeof msg), 1);
    assert_non_null(strstr(msg, "longer than 31 characters"));
}

static qf_mca *small_domain(void)
{
    qf_mca_config cfg;
    qf_mca_config_init(&cfg);
    assert_int_equal(qf_mca_config_set(&cfg, "columns", 6), QF_OK);
    assert_int_equal(qf_mca_config_set(&cfg, "rows", 6), QF_OK);
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_int_equal(qf_mca_create(&cfg, &m, msg, sizeof msg), QF_OK);
    assert_int_equal(qf_mca_step(m, 3), QF_OK);
    return m;
}

typedef int (*stream_writer)(const qf_mca *, FILE *, const char *, char *, size_t);

/* Writes the domain with `write` to a temporary stream; its first two lines into a and b. */
static void first_lines(stream_writer write, const qf_mca *m, char *a, char *b, size_t size)
{
    char msg[512] = "";
    FILE *f = tmpfile();
    assert_non_null(f);
    assert_int_equal(write(m, f, "a stream", msg, sizeof msg), 0);
    rewind(f);
    assert_non_null(fgets(a, (int)size, f));
    assert_non_null(fgets(b, (int)size, f));
    fclose(f);
}

static void test_stream_writers(void **state)
{
    (void)state;
    qf_mca *m = small_domain();
    char msg[512] = "", a[512], b[512];
    first_lines(mca_snapshot_write_xyz, m, a, b, sizeof a);
    assert_string_equal(a, "36\n");
    assert_non_null(strstr(b, "Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1"));
    assert_non_null(strstr(b, " step=3 "));
    first_lines(mca_snapshot_write_vtk, m, a, b, sizeof a);
    assert_string_equal(a, "# vtk DataFile Version 3.0\n");
    assert_non_null(strstr(b, "step 3, 36 automata"));
    assert_int_equal(mca_snapshot_write_xyz(m, NULL, "none", msg, sizeof msg), 1);
    assert_non_null(strstr(msg, "no stream"));
    qf_mca_destroy(m);
}

static void test_failures_reported(void **state)
{
    (void)state;
    qf_mca *m = small_domain();
    char msg[512] = "";
    FILE *full = fopen("/dev/full", "w");
    if (full != NULL) { /* every write, or the flush at the end, fails with ENOSPC */
        assert_int_equal(mca_snapshot_write_vtk(m, full, "the full device", msg, sizeof msg), 1);
        assert_non_null(strstr(msg, "writing 'the full device' failed"));
        fclose(full);
    }
    const char *missing = "no-such-directory-for-snapshots/s.xyz";
    assert_int_equal(mca_snapshot_save_xyz(m, missing, msg, sizeof msg), 1);
    assert_non_null(strstr(msg, missing));
    assert_int_equal(mca_snapshot_save_vtk(m, "", msg, sizeof msg), 1);
    FILE *f = fopen("no-such-directory-for-snapshots/s.xyz.part", "r");
    assert_null(f);
    qf_mca_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pattern),
        cmocka_unit_test(test_stream_writers),
        cmocka_unit_test(test_failures_reported),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
