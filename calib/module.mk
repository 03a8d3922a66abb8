# Calibration files are YAML (yaml-cpp).
LIB_PKGS += yaml-cpp
