# snake_case to CamelCase, for the type names CMake writes into generated headers:
# wmr_camel_case(carrot_iol out) sets out to CarrotIol.
function(wmr_camel_case name out)
  string(REPLACE "_" ";" words "${name}")
  set(camel "")
  foreach(word ${words})
    string(SUBSTRING "${word}" 0 1 first)
    string(SUBSTRING "${word}" 1 -1 rest)
    string(TOUPPER "${first}" first)
    string(APPEND camel "${first}${rest}")
  endforeach()
  set(${out} "${camel}" PARENT_SCOPE)
endfunction()
