# A scenario whose files are wrong: a route file without the waypoint it
# starts from, and a chart cell that is not there (tests/replay: every
# error names this file, the line and key, and the file's own error).
version: 1
name: bad_chart
duration_s: 10
origin: [47.2815, -122.4380, 0]
own_ship:
  route_file: ../routes/commencement-bay-inbound.rtz
  route_from_id: 9
chart:
  path: ../enc/NOWHERE/US5XX00M.000
