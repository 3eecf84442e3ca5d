target_sources(tessera_baker_lib PRIVATE
)
