# Tire cases of the thesis (Bhave 2016, ch. 4, Tables 1-3). SI units: normal_load N, mu -,
# width, length, tread_thickness, radius m. Read by rubberfric_ros.presets (kind 'tire').
# The tables vary the tread thickness between 8 and 24 mm; 8 mm (new car tire) is the default.
table1:
  label: Thesis Table 1, longitudinal force (slip ratio 0-0.15)
  source: Bhave (2016) Table 1; mu and load from Gim [39]
  normal_load: 1962.0
  mu: 1.241
  width: 0.16
  length: 0.10
  tread_thickness: 0.008
  radius: 0.4064
table2:
  label: Thesis Table 2, lateral force from slip angle (0-8 deg)
  source: Bhave (2016) Table 2; mu and load from Gim [39]
  normal_load: 1962.0
  mu: 1.19
  width: 0.16
  length: 0.10
  tread_thickness: 0.008
  radius: 0.4064
table3:
  label: Thesis Table 3, lateral force from camber (0-6 deg)
  source: Bhave (2016) Table 3; mu, load (500 lbf) and radius (16 in) from Gim [39]
  normal_load: 2224.9
  mu: 1.00
  width: 0.16
  length: 0.10
  tread_thickness: 0.008
  radius: 0.4064
