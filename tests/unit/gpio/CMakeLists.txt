# SPDX-License-Identifier: MIT
# GPIO driver tests. All run on the simulated chip except gpio_gpiod_backend
# (libgpiod against /dev, which has no chips in CI) and gpio_sim_kernel
# (Linux gpio-sim through configfs; skips unless root with gpio-sim loaded).
bb_add_gtest(gpio_sim_chip SOURCES test_sim_chip.cpp LIBS bb_gpio)
bb_add_gtest(gpio_event_clock SOURCES test_event_clock.cpp LIBS bb_gpio)
bb_add_gtest(gpio_status_led SOURCES test_status_led.cpp LIBS bb_gpio)
bb_add_gtest(gpio_led_target SOURCES test_led_target.cpp LIBS bb_gpio)
bb_add_gtest(gpio_pps_discipline SOURCES test_pps_discipline.cpp LIBS bb_gpio)
bb_add_gtest(gpio_gpiod_backend SOURCES test_gpiod_backend.cpp LIBS bb_gpio)
bb_add_gtest(gpio_sim_kernel SOURCES test_gpio_sim_kernel.cpp LIBS bb_gpio LABELS hil)
