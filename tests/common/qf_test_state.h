/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Test helpers for a model's whole state, the same for every model: its state hash, and a
 * copy of a handle through a checkpoint in memory (save, load). Each macro defines a static
 * inline function for the model qf_MODEL (no warning where a file does not call it).
 */
#ifndef QF_TEST_STATE_H
#define QF_TEST_STATE_H

#include <stdint.h>
#include <stdlib.h>

#include "qf_test.h"

/** Defines `static inline uint64_t hash_of(const qf_MODEL *)`: the handle's state hash. */
#define QF_TEST_DEFINE_HASH_OF(model)                                                          \
    static inline uint64_t hash_of(const qf_##model *handle)                                   \
    {                                                                                          \
        uint64_t h = 0;                                                                        \
        assert_status(qf_##model##_state_hash(handle, &h), QF_OK,                              \
                      qf_##model##_last_error(handle));                                        \
        return h;                                                                              \
    }

/** Defines `static inline qf_MODEL *reload(qf_MODEL *)`: a new handle loaded from a
 *  checkpoint of the handle saved into memory. */
#define QF_TEST_DEFINE_RELOAD(model)                                                           \
    static inline qf_##model *reload(qf_##model *handle)                                       \
    {                                                                                          \
        size_t size = 0;                                                                       \
        assert_status(qf_##model##_save(handle, NULL, 0, &size), QF_OK,                        \
                      qf_##model##_last_error(handle));                                        \
        unsigned char *buf = malloc(size);                                                     \
        assert_non_null(buf);                                                                  \
        assert_status(qf_##model##_save(handle, buf, size, &size), QF_OK,                      \
                      qf_##model##_last_error(handle));                                        \
        qf_##model *loaded = NULL;                                                             \
        char msg[QF_ERROR_MESSAGE_SIZE] = "";                                                  \
        assert_status(qf_##model##_load(buf, size, &loaded, msg, sizeof msg), QF_OK, msg);     \
        free(buf);                                                                             \
        return loaded;                                                                         \
    }

#endif
