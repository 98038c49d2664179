# SPDX-License-Identifier: MIT
# Installs the build into a scratch prefix and builds and runs a consumer project against it, outside
# the source tree (the way a user's find_package(gouge) sees it), then the API examples against the same prefix.
add_test(NAME install.consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_COMMAND}
                 ${PROJECT_SOURCE_DIR} $<IF:$<BOOL:${GOUGE_BUILD_CLI}>,cli,no-cli>)
set_tests_properties(install.consumer PROPERTIES LABELS "install" TIMEOUT 600)
