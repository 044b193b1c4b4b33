// Renders a glTF/OBJ export offscreen (OSMesa) for the docs: the file is loaded by assimp,
// a real glTF importer, not by IndoorKit, so the picture shows what a viewer gets.
//   build/tests/render_glb MODEL.glb OUT.png [--cut HEIGHT_M] [--size WxH]
// A cut-away: everything above --cut metres (default 1.2, local frame: y up) is clipped,
// as architects draw a plan view in 3D.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: render_glb MODEL.glb OUT.png [--cut HEIGHT_M] [--size WxH]\n");
    return 2;
  }
  double cut = 1.2;
  int W = 1600, H = 1000;
  for (int i = 3; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--cut")) cut = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--size")) std::sscanf(argv[i + 1], "%dx%d", &W, &H);
  }
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(argv[1], aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode) {
    std::fprintf(stderr, "%s: assimp cannot read it: %s\n", argv[1], importer.GetErrorString());
    return 1;
  }
  // Bounds of what stays below the cut.
  aiVector3D lo(1e30f, 1e30f, 1e30f), hi(-1e30f, -1e30f, -1e30f);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v) {
      const aiVector3D& p = scene->mMeshes[m]->mVertices[v];
      if (p.y > cut) continue;
      lo.x = std::min(lo.x, p.x), lo.y = std::min(lo.y, p.y), lo.z = std::min(lo.z, p.z);
      hi.x = std::max(hi.x, p.x), hi.y = std::max(hi.y, p.y), hi.z = std::max(hi.z, p.z);
    }
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  std::vector<unsigned char> buf(size_t(W) * H * 4);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, W, H)) {
    std::fprintf(stderr, "OSMesa context failed\n");
    return 1;
  }
  glViewport(0, 0, W, H);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const float ambient[] = {0.35f, 0.35f, 0.35f, 1}, diffuse[] = {0.5f, 0.5f, 0.5f, 1};
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  const aiVector3D c = (lo + hi) * 0.5f;
  const float size = std::max(hi.x - lo.x, hi.z - lo.z);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(30.0, double(W) / H, size * 0.05, size * 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const float dir[] = {0.4f, 1.0f, 0.6f, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  gluLookAt(c.x + size * 0.3, c.y + size * 1.3, c.z + size * 0.75, c.x, c.y, c.z, 0, 1, 0);
  const double plane[] = {0, -1, 0, cut};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  std::vector<const aiNode*> stack{scene->mRootNode};
  while (!stack.empty()) {
    const aiNode* n = stack.back();
    stack.pop_back();
    for (unsigned k = 0; k < n->mNumChildren; ++k) stack.push_back(n->mChildren[k]);
    for (unsigned k = 0; k < n->mNumMeshes; ++k) {
      const aiMesh* m = scene->mMeshes[n->mMeshes[k]];
      aiColor4D col(0.8f, 0.8f, 0.8f, 1);
      const aiMaterial* mat = scene->mMaterials[m->mMaterialIndex];
      if (mat->Get(AI_MATKEY_BASE_COLOR, col) != AI_SUCCESS) mat->Get(AI_MATKEY_COLOR_DIFFUSE, col);
      glColor3f(col.r, col.g, col.b);
      // Spaces show their floors (their wall faces coincide with the walls' own faces);
      // the floor slabs sit a hair lower so the room colours win the depth test.
      aiString mname;
      mat->Get(AI_MATKEY_NAME, mname);
      const bool space = std::strcmp(mname.C_Str(), "wall") != 0 && std::strcmp(mname.C_Str(), "floor") != 0;
      const bool slab = std::strcmp(mname.C_Str(), "floor") == 0;
      if (slab) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(2, 2);
      }
      glBegin(GL_TRIANGLES);
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        if (space && m->mNormals && m->mFaces[f].mNumIndices == 3 &&
            std::abs(m->mNormals[m->mFaces[f].mIndices[0]].y) < 0.9f)
          continue;
        for (unsigned j = 0; j < m->mFaces[f].mNumIndices; ++j) {
          const unsigned idx = m->mFaces[f].mIndices[j];
          if (m->mNormals) glNormal3f(m->mNormals[idx].x, m->mNormals[idx].y, m->mNormals[idx].z);
          glVertex3f(m->mVertices[idx].x, m->mVertices[idx].y, m->mVertices[idx].z);
        }
      }
      glEnd();
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
  }
  glFinish();
  cv::Mat rgba(H, W, CV_8UC4, buf.data()), bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  cv::flip(bgr, bgr, 0);
  if (!cv::imwrite(argv[2], bgr)) {
    std::fprintf(stderr, "%s: cannot write\n", argv[2]);
    return 1;
  }
  OSMesaDestroyContext(ctx);
  std::printf("%s: %u meshes rendered by assimp+OSMesa -> %s\n", argv[1], scene->mNumMeshes, argv[2]);
  return 0;
}
