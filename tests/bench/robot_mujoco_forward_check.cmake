# ctest script: the forward robot (efforts from the committed tables) by MuJoCo's RK4
# (robot_mujoco_forward) and by `ergon run robot-forward.bgm` over 0..T_END: the joints must
# agree within TOL (absolute, rad and m). Variables: MUJOCO (robot_mujoco_forward), ERGON,
# COMPARE (csv_compare), MODEL (models/robot-rrp/robot-forward.bgm), STEP (RK4 step [s]),
# T_END [s], TOL, DIR (a scratch directory).
cmake_minimum_required(VERSION 3.25)
file(MAKE_DIRECTORY "${DIR}")
get_filename_component(model_dir "${MODEL}" DIRECTORY)

# Both runs, then the comparison; any failure fails the test.
execute_process(COMMAND "${MUJOCO}" --efforts "${model_dir}/forward-efforts" --step ${STEP}
                        --t-end ${T_END} --out "${DIR}/mujoco.csv" COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${ERGON}" run "${MODEL}" --t-end ${T_END} -q -o "${DIR}/ergon.csv"
                COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${COMPARE}" "${DIR}/mujoco.csv" "${DIR}/ergon.csv" --abs ${TOL}
                COMMAND_ERROR_IS_FATAL ANY)
