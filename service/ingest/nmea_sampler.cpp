// SPDX-License-Identifier: MIT
#include <bb/ingest/nmea_sampler.h>

#include <cerrno>
#include <cmath>
#include <cstring>

namespace bb::ingest {

int64_t nmeaTimeOfDay(const bb_nmea_message &m)
{
	int64_t t = BB_NMEA_TIME_NONE;
	switch (m.type) {
	case BB_NMEA_GGA:
		t = m.gga.time_ns;
		break;
	case BB_NMEA_RMC:
		t = m.rmc.time_ns;
		break;
	case BB_NMEA_GLL:
		t = m.gll.time_ns;
		break;
	case BB_NMEA_GST:
		t = m.gst.time_ns;
		break;
	case BB_NMEA_GNS:
		t = m.gns.time_ns;
		break;
	case BB_NMEA_ZDA:
		t = m.zda.time_ns;
		break;
	default:
		break;
	}
	return t == BB_NMEA_TIME_NONE ? -1 : t;
}

NmeaSampler::NmeaSampler(const NmeaSamplerConfig &c) : cfg_(c)
{
	// 10 bits a character (start, 8 data, stop) is what every NMEA talker
	// sends; 7E1 or 8N2 add a bit and we are off by a tenth of a character.
	byte_ns_ = c.baud_bd > 0 ? 10.0e9 / c.baud_bd : 0.0;
	bb_nmea_framer_config fc{};
	fc.max_length = (uint16_t)c.max_sentence_length;
	fc.require_checksum = c.require_checksum;
	bb_nmea_framer_init(&framer_, &fc);
	bb_ais_assembler_init(&ais_, 2000000000ULL);
}

void NmeaSampler::feed(const uint8_t *data, size_t len, uint64_t t_rx_ns, const SampleSink &sink)
{
	size_t at = 0; // index in this read of the next byte to scan
	while (at < len) {
		bb_nmea_sentence s;
		size_t used = 0;
		const int ret = bb_nmea_framer_push(&framer_, data + at, len - at, &used, &s);
		at += used;
		if (ret == -EAGAIN)
			break;
		if (ret < 0)
			continue; // counted by the framer
		// First byte of the sentence: the framer has consumed up to its
		// terminator (CR, or LF alone), one byte after the text.
		const double back = ((double)at - (double)(s.len + 1)) * byte_ns_;
		const int64_t t = (int64_t)t_rx_ns + (int64_t)std::llround(back);
		sentence(s, t > 0 ? (uint64_t)t : 0, sink);
	}
}

void NmeaSampler::flush(const SampleSink &sink)
{
	bb_nmea_sentence s;
	bb_nmea_framer_flush(&framer_, &s);
	emitEpoch(sink);
}

void NmeaSampler::safetyText(const bb_ais_msg &m, uint64_t t_start_ns, const SampleSink &sink)
{
	if (!sink.ais_text)
		return;
	AisSafetyText x;
	x.t_meas_ns = t_start_ns > cfg_.latency_ns ? t_start_ns - cfg_.latency_ns : 0;
	x.source = cfg_.source;
	x.mmsi = m.mmsi;
	x.msg_type = m.type;
	x.dest_mmsi = m.type == 12 ? m.safety.dest_mmsi : 0;
	x.own_mmsi = own_mmsi_;
	x.own = m.own != 0;
	// The decoder NUL-terminates within the array; strnlen is for safety.
	x.text.assign(m.safety.text, strnlen(m.safety.text, sizeof m.safety.text));
	sink.ais_text(x);
}

void NmeaSampler::sentence(const bb_nmea_sentence &s, uint64_t t_start_ns, const SampleSink &sink)
{
	if (s.start == '!') {
		bb_ais_payload p;
		bb_ais_msg m;
		const int r = bb_ais_assembler_push(&ais_, s.text, s.len, t_start_ns, &p);
		if (r < 0) {
			ais_rejected_++;
		} else if (r == 1 && bb_ais_decode(&p, &m, nullptr) == 0) {
			ais_types_[m.type]++;
			if (m.own && m.mmsi)
				own_mmsi_ = m.mmsi;
			if (m.type == 12 || m.type == 14)
				safetyText(m, t_start_ns, sink);
			bb_ais_report rep;
			if (sink.ais && bb_ais_report_fill(&m, &rep) == 0) {
				rep.hdr.t_rx_ns = t_start_ns;
				rep.hdr.t_meas_ns = t_start_ns > cfg_.latency_ns ? t_start_ns - cfg_.latency_ns : 0;
				rep.hdr.seq = ais_seq_++;
				rep.hdr.source = cfg_.source;
				sink.ais(rep);
			}
		} else if (r == 1) {
			ais_rejected_++;
		}
		return;
	}
	bb_nmea_message m;
	if (bb_nmea_framer_decode(&framer_, &s, &m) != 0)
		return;
	by_type_[bb_nmea_type_name(m.type)]++;
	bb_attitude a;
	if (bb_nmea_attitude_from(&m, t_start_ns, cfg_.latency_ns, &a) == 0) {
		a.roll_rad *= cfg_.roll_sign;
		a.pitch_rad *= cfg_.pitch_sign;
		a.heave_m *= cfg_.heave_sign;
		emit(a, attitude_seq_, attitudes_, sink.attitude);
		// A PASHR's heading, when its unit has one, is a heading like any.
		bb_heading h;
		if (bb_nmea_heading_from(&m, t_start_ns, cfg_.latency_ns, &h) == 0 && (h.hdr.flags & BB_SAMPLE_VALID))
			emit(h, heading_seq_, headings_, sink.heading);
		return;
	}
	bb_heading h;
	if (bb_nmea_heading_from(&m, t_start_ns, cfg_.latency_ns, &h) == 0)
		return emit(h, heading_seq_, headings_, sink.heading);
	bb_water_speed w;
	if (bb_nmea_water_speed_from(&m, t_start_ns, cfg_.latency_ns, &w) == 0)
		return emit(w, water_seq_, water_speeds_, sink.water);
	bb_rate_of_turn r;
	if (bb_nmea_rate_of_turn_from(&m, t_start_ns, cfg_.latency_ns, &r) == 0)
		return emit(r, rot_seq_, rates_of_turn_, sink.rot);
	bb_radar_target rt;
	if (bb_nmea_radar_target_from(&m, t_start_ns, cfg_.latency_ns, &rt) == 0)
		return emit(rt, radar_seq_, radar_targets_, sink.radar);
	if (m.type == BB_NMEA_WPL || m.type == BB_NMEA_RTE || m.type == BB_NMEA_RMB) {
		if (sink.route)
			sink.route(m, t_start_ns);
		return;
	}
	gnssMessage(m, t_start_ns, sink);
}

void NmeaSampler::gnssMessage(const bb_nmea_message &m, uint64_t t_start_ns, const SampleSink &sink)
{
	const int64_t tod = nmeaTimeOfDay(m);
	if (epoch_open_ && tod >= 0 && epoch_tod_ns_ >= 0 && tod != epoch_tod_ns_) {
		end_type_ = last_type_; // the previous epoch ended with that type
		emitEpoch(sink);
	}
	if (!epoch_open_) {
		bb_gnss_fix f;
		bb_nmea_gnss_fix_init(&f, t_start_ns, cfg_.latency_ns);
		if (bb_nmea_gnss_fix_merge(&f, &m) == -ENOMSG)
			return; // not a GNSS sentence: no epoch to open
		epoch_ = f;
		epoch_open_ = true;
		epoch_tod_ns_ = tod;
	} else if (bb_nmea_gnss_fix_merge(&epoch_, &m) == -ENOMSG) {
		return;
	}
	if (tod >= 0)
		epoch_tod_ns_ = tod;
	last_type_ = m.type;
	if (m.type == end_type_)
		emitEpoch(sink);
}

void NmeaSampler::emitEpoch(const SampleSink &sink)
{
	if (!epoch_open_)
		return;
	epoch_open_ = false;
	epoch_.hdr.seq = gnss_seq_++;
	epoch_.hdr.source = cfg_.source;
	fixes_++;
	if (sink.gnss)
		sink.gnss(epoch_);
}

} // namespace bb::ingest
