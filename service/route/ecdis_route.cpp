// SPDX-License-Identifier: MIT
#include <bb/route/ecdis_route.h>

#include <algorithm>
#include <cerrno>

namespace bb::route {

int EcdisRoute::addWaypoint(const std::string &id, double lat_deg, double lon_deg)
{
	if (id.empty() || !(std::abs(lat_deg) <= 90) || !(std::abs(lon_deg) <= 180)) {
		c_.rejected++;
		return -EINVAL;
	}
	wpts_[id] = Position{lat_deg, lon_deg, order_++};
	if (wpts_.size() > kMaxWaypoints) {
		// A plotter that sends its whole waypoint store: keep the newest.
		auto oldest = std::min_element(wpts_.begin(), wpts_.end(), [](const auto &a, const auto &b) {
			return a.second.order < b.second.order;
		});
		wpts_.erase(oldest);
	}
	c_.waypoints++;
	return 0;
}

int EcdisRoute::addRouteSentence(int total, int number, bool working, const std::string &route_id,
				 const std::vector<std::string> &waypoints)
{
	if (total < 1 || number < 1 || number > total) {
		c_.rejected++;
		return -EINVAL;
	}
	if (number == 1) {
		group_id_ = route_id;
		group_total_ = total;
		group_working_ = working;
		group_.clear();
		group_next_ = 1;
	}
	if (number != group_next_ || total != group_total_ || route_id != group_id_ || working != group_working_ ||
	    group_.size() + waypoints.size() > kMaxRouteLength) {
		// A lost or interleaved sentence: the group cannot be trusted.
		group_next_ = 0;
		group_.clear();
		c_.rejected++;
		return -EINVAL;
	}
	group_.insert(group_.end(), waypoints.begin(), waypoints.end());
	c_.route_sentences++;
	if (++group_next_ <= group_total_)
		return 0;
	group_next_ = 0;
	complete_id_ = group_id_;
	complete_ = group_;
	return 1;
}

bool EcdisRoute::take(Route *out)
{
	if (complete_.size() < 2)
		return false;
	Route r;
	r.format = RouteFormat::kNmea;
	r.format_version = "0183";
	r.name = complete_id_;
	for (size_t i = 0; i < complete_.size(); i++) {
		const auto p = wpts_.find(complete_[i]);
		if (p == wpts_.end()) {
			c_.incomplete++;
			complete_.clear(); // counted once; the next RTE group tries again
			return false;
		}
		Waypoint w;
		w.id = (int64_t)i + 1;
		w.name = complete_[i];
		w.lat_deg = p->second.lat_deg;
		w.lon_deg = p->second.lon_deg;
		r.waypoints.push_back(w);
	}
	r.legs.resize(r.waypoints.size() - 1);
	auto same = [](const Route &a, const Route &b) {
		if (a.name != b.name || a.waypoints.size() != b.waypoints.size())
			return false;
		for (size_t i = 0; i < a.waypoints.size(); i++)
			if (a.waypoints[i].name != b.waypoints[i].name || a.waypoints[i].lat_deg != b.waypoints[i].lat_deg ||
			    a.waypoints[i].lon_deg != b.waypoints[i].lon_deg)
				return false;
		return true;
	};
	if (have_last_ && same(r, last_))
		return false;
	last_ = r;
	have_last_ = true;
	c_.routes++;
	*out = r;
	return true;
}

void EcdisRoute::steering(const std::string &dest_id, double xte_m, uint64_t t_ns)
{
	dest_id_ = dest_id;
	xte_m_ = xte_m;
	steer_t_ns_ = t_ns;
}

} // namespace bb::route
