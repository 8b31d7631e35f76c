# ASan + UBSan leg: -DUTAHGL_SANITIZE=ON.
if(UTAHGL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
