# SPDX-License-Identifier: GPL-3.0-or-later
# Units, vehicle files and built-in vehicles (fr_vehicle: the reader, without the physics).
flatride_test(test_vehicle_units SOURCES test_units.c LIBS fr_vehicle)
flatride_test(test_vehicle_bad SOURCES test_vehicle_bad.c LIBS fr_vehicle)
flatride_test(test_vehicle SOURCES test_vehicle.c LIBS fr_vehicle)
flatride_test(test_vehicle_set_si SOURCES test_vehicle_set_si.c LIBS fr_vehicle)
flatride_test(test_vehicle_spec SOURCES test_vehicle_spec.c LIBS fr_vehicle)
