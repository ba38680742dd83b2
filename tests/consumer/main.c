/* The installed-package consumer: the version, a scene JSON loaded and counted, the built-in PDDL
 * domain. argv[1]: a scene JSON (data/tray_init.json). Prints one line; exit 0 on success. */
#include <srp/srp.h>

#include <stdio.h>

int main(int argc, char **argv) {
  srp_scene *scene = NULL;
  srp_domain *domain = NULL;
  int32_t n = -1;
  size_t pddl = 0;
  if (argc < 2) {
    fprintf(stderr, "usage: srp_consumer SCENE.json\n");
    return 2;
  }
  if (srp_version() != SRP_VERSION_NUMBER) {
    fprintf(stderr, "header %d, library %u\n", SRP_VERSION_NUMBER, (unsigned)srp_version());
    return 1;
  }
  if (srp_scene_load_json(argv[1], &scene) != SRP_OK || srp_scene_count(scene, &n) != SRP_OK ||
      srp_domain_default(&domain) != SRP_OK ||
      srp_domain_to_pddl(domain, NULL, 0, &pddl) != SRP_E_BUFFER_TOO_SMALL) {
    fprintf(stderr, "srp_consumer: %s\n", srp_last_error());
    return 1;
  }
  printf("srp %s: %d objects in %s, built-in domain %zu bytes of PDDL\n", srp_version_string(), (int)n,
         argv[1], pddl);
  srp_domain_destroy(domain);
  srp_scene_destroy(scene);
  return 0;
}
