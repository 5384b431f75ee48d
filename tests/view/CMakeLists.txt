# `taugait view`: its HTTP side through cpp-httplib's client, and the page in Debian's Chromium
find_package(nlohmann_json 3 REQUIRED)
# (playwright-core from tests/view/js/package-lock.json, installed by scripts/setup.sh).
taugait_test(test_view_server LABEL unit SOURCES test_view_server.cpp LIBS taugait_view_core PkgConfig::HTTPLIB)
taugait_test(test_view_page LABEL integration DOMAIN 45 SOURCES test_view_page.cpp
             LIBS taugait_robot taugait_sim nlohmann_json::nlohmann_json yaml-cpp TIMEOUT 300)
