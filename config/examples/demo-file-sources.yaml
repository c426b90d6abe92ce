# Two NMEA inputs read from files instead of ttys: gpsd's regression captures
# of a Skytraq receiver (GNSS + THS/HDT heading) and of a mixed NMEA/AIS feed.
# File sources are delivered at the configured baud rate, as a UART would.
# Relative paths are relative to this file's folder.
version: 1
sensors:
  serial:
    - name: gnss
      device: ../../tests/data/nmea-gpsd/skytraq-PX1172RH_DS.log
      baud: 9600
      role: mixed
      latency_ms: 110
      # This receiver's GGA is 84 characters, past NMEA 0183's 82.
      max_sentence_length: 120
    - name: ais
      device: ../../tests/data/nmea-gpsd/ais-nmea.log
      baud: 38400
      role: ais
      latency_ms: 0
