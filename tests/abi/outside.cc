// SPDX-License-Identifier: GPL-3.0-or-later
// A C++ host of the installed library: built with only
// `c++ outside.cc $(pkg-config --cflags --libs libquasifluid)` (and by the CMake project in
// cmake-user/), it owns a chain through std::unique_ptr, runs it, reads an observation and a
// refused value's message, as a C++ program embedding the library would.
// Exit 0 on success; on failure it names what went wrong.
#include <quasifluid/quasifluid.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace {

struct chain_deleter {
    void operator()(qf_chain *c) const { qf_chain_destroy(c); }
};
using chain_ptr = std::unique_ptr<qf_chain, chain_deleter>;

int failures = 0;

void check(bool ok, const std::string &what)
{
    if (!ok) {
        std::fprintf(stderr, "outside.cc: FAILED: %s\n", what.c_str());
        failures++;
    }
}

} // namespace

int main()
{
    check(qf_abi_version() == QF_ABI_VERSION, "qf_abi_version() == QF_ABI_VERSION");
    check(qf_observation_size() == sizeof(qf_observation), "sizeof(qf_observation)");

    qf_chain_config cfg;
    check(qf_chain_config_init(&cfg) == QF_OK, "qf_chain_config_init");
    check(qf_chain_config_set(&cfg, "layers", 6) == QF_OK, "layers = 6");
    check(qf_chain_config_set_string(&cfg, "integrator", "rk4") == QF_OK, "integrator = rk4");
    check(qf_chain_config_set(&cfg, "damping", -1) == QF_ERR_OUT_OF_RANGE, "damping = -1 refused");
    check(std::strstr(qf_chain_config_last_error(&cfg), "damping") != nullptr,
          "the message names damping");

    char message[QF_ERROR_MESSAGE_SIZE] = "";
    qf_chain *raw = nullptr;
    qf_status status = qf_chain_create(&cfg, &raw, message, sizeof message);
    chain_ptr chain(raw);
    if (status != QF_OK || !chain) {
        std::fprintf(stderr, "outside.cc: qf_chain_create: %s: %s\n", qf_status_string(status),
                     message);
        return 1;
    }
    check(qf_chain_step(chain.get(), 100) == QF_OK, "qf_chain_step(100)");
    qf_observation obs;
    obs.struct_size = sizeof obs;
    check(qf_chain_observe(chain.get(), &obs) == QF_OK, "qf_chain_observe");
    check(obs.step == 100 && obs.time > 0 && std::isfinite(obs.kinetic_energy),
          "100 steps observed with a finite state");
    std::printf("C++ host: libquasifluid %s, %llu steps, t = %g s\n", qf_version_string(),
                static_cast<unsigned long long>(obs.step), obs.time);
    return failures == 0 ? 0 : 1;
}
