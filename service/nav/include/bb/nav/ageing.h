// SPDX-License-Identifier: MIT
// When an AIS target is stale and when it is lost: the nominal reporting
// intervals of ITU-R M.1371-5 Annex 1 (Tables 1 to 3) and the rules built
// on them. The table and its sources are in docs/NAV.md, "Ageing".
#pragma once

#include <bb/nav/nav_types.h>

#include <cstdint>

namespace bb::nav {

constexpr double kKnot_m_s = 1852.0 / 3600.0;

// The class of station that sends AIS message type MSG_TYPE (1..27):
// kA for 1-3, kB for 18 and 19, kLongRange for 27, kAton for 21, kNone for
// everything else (static data and base stations do not age a position).
AisClass aisClassOfMessage(uint8_t msg_type);

// The nominal reporting interval (s) of a station of class C that last
// reported SOG_M_S (NAN if not available) and NAV_STATUS (0..15):
//   class A: at anchor (1) or moored (5) and SOG <= 3 kn: 180 s; else
//            SOG < 14 kn (or unknown): 10 s; 14..23 kn: 6 s; > 23 kn: 2 s
//   class B: SOG <= 2 kn: 180 s; else 30 s (the carrier-sense unit's rate,
//            the slower of the two class B kinds: the report does not say
//            which kind sent it)
//   long range (27): 180 s;  aids (21): 180 s
// The faster "changing course" rows are not used: the longer interval never
// flags a turning ship stale too early. kNone gives NAN.
double nominalReportInterval_s(AisClass c, double sog_m_s, uint8_t nav_status);

// A target is stale once its last report is older than stale_factor
// nominal intervals, and removed ("lost") once it is older than
// max(lost_after_s, 2 x the stale time). A NAN interval (no position yet)
// is never stale and is lost after lost_after_s.
double staleAfter_s(double interval_s, const NavDisplayParams &p);
double lostAfter_s(double interval_s, const NavDisplayParams &p);

// Age (s) of a report at T_MEAS_NS seen at T_NS; 0 when the report is
// newer than T_NS (it is not negative: a future report is fresh).
double reportAge_s(uint64_t t_meas_ns, uint64_t t_ns);

} // namespace bb::nav
