cmake_minimum_required(VERSION 3.22)
# One mutant's source (cmake -P, run by the build; CgLab.cmake): SOLUTION with PATCHFILE
# applied, written to OUT. The patch's context must match exactly (no fuzz; an offset is fine,
# since an edit elsewhere in the solution moves lines): a hunk whose context has changed may no
# longer change the line its author meant. When the patch does not apply, the build goes on:
# OUT is the solution unchanged, one line names the patch and the command that remakes it, and
# does-not-apply.txt beside OUT keeps that line for the mutant's meta-check, which fails with
# it. built-from.patch beside OUT is the patch this build used: the meta-check compares its diff
# with the patch's own, so a patch edited since the last build fails as "rebuild", never passes.
#   -DPATCH=patch -DSOLUTION=... -DPATCHFILE=... -DOUT=... -DROOT=source dir -DLAB=id -DNAME=...
get_filename_component(dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${dir}")
set(stamp "${dir}/does-not-apply.txt")
file(REMOVE "${stamp}" "${OUT}.tmp" "${OUT}.rej")
execute_process(COMMAND "${PATCH}" --quiet --force --batch --fuzz=0 -o "${OUT}.tmp"
                        -r "${OUT}.rej" "${SOLUTION}" "${PATCHFILE}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
file(REMOVE "${OUT}.rej")
file(READ "${PATCHFILE}" applied)
file(WRITE "${dir}/built-from.patch" "${applied}")
if(rc EQUAL 0)
    file(RENAME "${OUT}.tmp" "${OUT}")
    return()
endif()
file(REMOVE "${OUT}.tmp")
file(RELATIVE_PATH patch_name "${ROOT}" "${PATCHFILE}")
file(RELATIVE_PATH solution_name "${ROOT}" "${SOLUTION}")
string(CONCAT line "${patch_name}: no longer applies to ${solution_name} (its context changed); "
       "remake it with tools/labs mutant ${LAB} ${NAME} --refresh, or --from an edited copy")
file(WRITE "${stamp}" "${line}\n")
file(READ "${SOLUTION}" solution)
file(WRITE "${OUT}" "${solution}")
message("${line}")
