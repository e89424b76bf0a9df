# The paper's figures and claims, reproduced (docs/paper-reproduction.md).
# paper_figures runs the paper's four cases (and two extra runs) and writes
# data files and numbers.md; the `figures` target (not part of ALL) runs it
# and gnuplot to regenerate docs/figures/*.png and docs/figures/numbers.md:
#   cmake --build build --target figures
add_executable(paper_figures paper_figures.c)
target_link_libraries(paper_figures PRIVATE fretwear m)

find_program(GNUPLOT_EXECUTABLE gnuplot)
set(FIG_DATA ${CMAKE_CURRENT_BINARY_DIR}/data)
set(FIG_OUT ${PROJECT_SOURCE_DIR}/docs/figures)
if(GNUPLOT_EXECUTABLE)
  set(FIG_PLOTS)
  foreach(fig fig1 fig2 fig3)
    list(APPEND FIG_PLOTS COMMAND ${GNUPLOT_EXECUTABLE}
         -e "data='${FIG_DATA}'" -e "out='${FIG_OUT}/${fig}.png'"
         ${CMAKE_CURRENT_SOURCE_DIR}/${fig}.gp)
  endforeach()
  add_custom_target(figures
    COMMAND ${CMAKE_COMMAND} -E make_directory ${FIG_DATA} ${FIG_OUT}
    COMMAND ${CMAKE_COMMAND} -E env OPENBLAS_NUM_THREADS=1
            $<TARGET_FILE:paper_figures> ${FIG_DATA}
    COMMAND ${CMAKE_COMMAND} -E copy ${FIG_DATA}/numbers.md ${FIG_OUT}/numbers.md
    ${FIG_PLOTS}
    DEPENDS paper_figures
    COMMENT "Regenerating docs/figures (paper_figures, gnuplot)"
    VERBATIM)
else()
  add_custom_target(figures
    COMMAND ${CMAKE_COMMAND} -E echo
            "figures: gnuplot not found (apt-get install gnuplot-nox)"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()
