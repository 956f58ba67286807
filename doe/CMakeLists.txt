file(GLOB_RECURSE PANTOPT_DOE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pantopt_layer(doe
  SOURCES ${PANTOPT_DOE_SOURCES}
  PUBLIC_DEPS pantopt::optimize pantopt::surrogate pantopt::core
  PRIVATE_DEPS Boost::boost
)
