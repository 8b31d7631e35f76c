# Warnings are errors, for the library and everything built beside it.
add_compile_options(-Wall -Wextra -Werror)
