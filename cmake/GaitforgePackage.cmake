# `cpack -G DEB` in a build tree: a Debian package of the install rules (README "Install").
set(CPACK_PACKAGE_NAME gaitforge)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "evolves walking gaits for the simulated NAO of the RoboCup 3D simulation league")
set(CPACK_PACKAGE_DESCRIPTION
    "An rcssserver3d 0.7.3-compatible server (gaitforge-server), a NAO agent walking Fourier gaits (gaitforge-agent), the paper's GA and pagmo2 optimisers over a file loop (gaitforge-evolve, gaitforge-trial, gaitforge-slurm-worker), a browser viewer of games and monitor logs (gaitforge-view), with configs and plot scripts in /usr/share/gaitforge.")
set(GAITFORGE_PACKAGE_MAINTAINER "gaitforge maintainers <maintainers@gaitforge.invalid>"
    CACHE STRING "The Maintainer field of the Debian package")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${GAITFORGE_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Depends from the programs' shared libraries (libode8, libfmt9, libpagmo, ...) by dpkg-shlibdeps.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The plot scripts run under /usr/bin/python3 with matplotlib; gaitforge-view serves libjs-three.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-matplotlib, libjs-three")
set(CPACK_GENERATOR DEB)
include(CPack)
