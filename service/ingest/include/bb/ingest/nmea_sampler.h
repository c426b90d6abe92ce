// SPDX-License-Identifier: MIT
// Raw bytes of one NMEA input (a serial port, a UDP socket or a recorded
// channel) -> the shared samples the filter and the overlays take: one GNSS
// fix per receiver epoch, one heading per heading sentence, one speed
// through water per VHW, one rate of turn per ROT, one roll/pitch/heave
// per PASHR, PHTRO or attitude XDR (and a heading per PASHR that has one),
// one AIS report per complete AIS message. Live inputs and replay run this same code.
//
// Time: each sentence's receive time is that of its first byte, from the
// read's receive stamp (the driver's, back-dated to the first byte of the
// read) plus the line time of the bytes before it at the configured baud
// rate. t_meas = that minus the port's configured latency.
//
// GNSS epochs: a receiver sends several sentences per fix (GGA, RMC, GST,
// VTG ...). They are merged into one bb_gnss_fix, stamped with the first
// sentence of the epoch. An epoch ends when a sentence with another UTC time
// of day arrives, or, once learnt, at the sentence type that ended the
// previous epoch (gpsd's end-of-cycle detection), so the fix is out as soon
// as its last sentence is in rather than one epoch later.
#pragma once

#include <bb/ais.h>
#include <bb/nmea.h>
#include <bb/nmea_framer.h>
#include <bb/sample.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace bb::ingest {

// An AIS safety related text (type 12, addressed, or 14, broadcast) as it
// was received. The text is the sender's and untrusted: service/nav's
// SafetyMessageList sanitises it before anything shows it.
struct AisSafetyText {
	uint64_t t_meas_ns = 0;  // CLOCK_MONOTONIC ns: the first sentence's start, less the port's latency
	uint16_t source = 0;     // index of the input in the configuration
	uint32_t mmsi = 0;       // the sender
	uint8_t msg_type = 0;    // 12 or 14
	uint32_t dest_mmsi = 0;  // type 12's addressee; 0 for type 14
	uint32_t own_mmsi = 0;   // own station's, learnt from its VDO sentences on this port; 0 if none yet
	bool own = false;        // sent by own station (VDO)
	std::string text;        // as decoded, at most BB_AIS_TEXT_MAX characters
};

struct SampleSink {
	std::function<void(const bb_gnss_fix &)> gnss;
	std::function<void(const bb_heading &)> heading;
	std::function<void(const bb_water_speed &)> water;
	std::function<void(const bb_rate_of_turn &)> rot;
	std::function<void(const bb_attitude &)> attitude;
	std::function<void(const bb_ais_report &)> ais;
	std::function<void(const bb_radar_target &)> radar; // TTM, TLL
	// The route an ECDIS sends (WPL, RTE) and the leg it steers (RMB), as
	// decoded, with the time the sentence's first byte arrived.
	std::function<void(const bb_nmea_message &, uint64_t t_rx_ns)> route;
	std::function<void(const AisSafetyText &)> ais_text; // AIS types 12 and 14
};

struct NmeaSamplerConfig {
	uint16_t source = 0;          // index of the input in the configuration
	int baud_bd = 0;              // 0: unknown (UDP): no line-time correction
	uint64_t latency_ns = 0;
	int max_sentence_length = 164;
	bool require_checksum = false;
	// The port's sign conventions (sensors.serial[].roll_positive ...):
	// -1 turns its roll, pitch or heave into bb_attitude's.
	float roll_sign = 1, pitch_sign = 1, heave_sign = 1;
};

class NmeaSampler
{
public:
	explicit NmeaSampler(const NmeaSamplerConfig &c);

	// The bytes of one read received at t_rx_ns (first byte).
	void feed(const uint8_t *data, size_t len, uint64_t t_rx_ns, const SampleSink &sink);
	// End of input: emit the open epoch.
	void flush(const SampleSink &sink);

	const bb_nmea_counters &counters() const { return framer_.counters; }
	const std::map<std::string, uint64_t> &sentences() const { return by_type_; }
	const std::map<int, uint64_t> &aisTypes() const { return ais_types_; }
	uint64_t aisRejected() const { return ais_rejected_; }
	// Own station's MMSI from the VDO sentences seen; 0 if none yet.
	uint32_t ownMmsi() const { return own_mmsi_; }
	uint64_t fixes() const { return fixes_; }
	uint64_t headings() const { return headings_; }
	uint64_t waterSpeeds() const { return water_speeds_; }
	uint64_t ratesOfTurn() const { return rates_of_turn_; }
	uint64_t attitudes() const { return attitudes_; }
	uint64_t radarTargets() const { return radar_targets_; }

private:
	void sentence(const bb_nmea_sentence &s, uint64_t t_start_ns, const SampleSink &sink);
	void gnssMessage(const bb_nmea_message &m, uint64_t t_start_ns, const SampleSink &sink);
	void emitEpoch(const SampleSink &sink);
	void safetyText(const bb_ais_msg &m, uint64_t t_start_ns, const SampleSink &sink);
	// One sample of a single sentence (heading, water speed, rate of turn):
	// numbered and sourced, counted, handed to its sink if there is one.
	template <class Sample>
	void emit(Sample &x, uint32_t &seq, uint64_t &count, const std::function<void(const Sample &)> &to)
	{
		x.hdr.seq = seq++;
		x.hdr.source = cfg_.source;
		count++;
		if (to)
			to(x);
	}

	NmeaSamplerConfig cfg_;
	double byte_ns_ = 0;
	bb_nmea_framer framer_;
	bb_ais_assembler ais_;
	std::map<std::string, uint64_t> by_type_;
	std::map<int, uint64_t> ais_types_;
	uint32_t own_mmsi_ = 0;
	uint64_t ais_rejected_ = 0, fixes_ = 0, headings_ = 0, water_speeds_ = 0, rates_of_turn_ = 0, attitudes_ = 0,
		 radar_targets_ = 0;
	uint32_t gnss_seq_ = 0, heading_seq_ = 0, water_seq_ = 0, rot_seq_ = 0, attitude_seq_ = 0, ais_seq_ = 0,
		 radar_seq_ = 0;

	bool epoch_open_ = false;
	bb_gnss_fix epoch_{};
	int64_t epoch_tod_ns_ = -1;            // UTC time of day of the epoch; -1 unknown
	int last_type_ = -1;                    // type of the last sentence merged
	int end_type_ = -1;                     // learnt: the type that ends an epoch
};

// The UTC time of day a GNSS message carries, or -1.
int64_t nmeaTimeOfDay(const bb_nmea_message &m);

} // namespace bb::ingest
