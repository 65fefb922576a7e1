#pragma once
// DDS domain ids. Every process of one stack uses the same id; parallel test processes use
// different ids so that ctest -j runs cannot see each other.

namespace usv::dds {

/// Largest domain id whose well-known UDP ports fit below 65536 (7400 + 250 * id + ...).
inline constexpr int kMaxDomainId = 232;

/// The domain id from the environment variable USV_DDS_DOMAIN if set and valid, else
/// `fallback`.
int domain_id_from_env(int fallback = 0);

/// A domain id derived from this process's id (1..200), for tests: each test process gets
/// its own domain, and child processes it starts are told the id explicitly.
int domain_id_for_this_process();

}  // namespace usv::dds
