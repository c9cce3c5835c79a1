// Temporary: the cost of each actor of the playback scene during continuous play, by hiding it.
#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkMapper.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkProp.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
#include <string>
#include <algorithm>
#include "core/sim/TrackLoader.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"
using namespace sharksim;
int main(int argc, char** argv) {
  const AnalysisOptions options;
  TrackFile file = loadTrackFile(argv[1], options);
  QcTable table = takeAndAnalyseIndividual(file, 0, options);
  Simulation sim(table);
  for (int k = -1; k < (std::getenv("ONLYALL") ? 0 : 60); ++k) {
    render::OffscreenView view(1034, 588);
    render::PlaybackScene scene;
    render::PlaybackOptions po;
    po.title = "x";
    if (std::getenv("PREP")) scene.build(sim, table, view.renderer(), po, render::preparePlaybackScene(sim, table, po)); else scene.build(sim, table, view.renderer(), po);
    double t = sim.startTime_s();
    scene.setTime(t, 0.0);
    view.render();
    vtkPropCollection* props = view.renderer()->GetViewProps();
    props->InitTraversal();
    std::vector<vtkProp*> list;
    while (vtkProp* p = props->GetNextProp()) list.push_back(p);
    if (k >= static_cast<int>(list.size())) break;
    std::string what = "all";
    vtkProp* victim = k >= 0 ? list[k] : nullptr;
    if (victim) {
      char buf[300];
      auto* a = vtkActor::SafeDownCast(victim);
      auto* pd = a && a->GetMapper() ? vtkPolyData::SafeDownCast(a->GetMapper()->GetInput()) : nullptr;
      std::snprintf(buf, sizeof buf, "#%d %s %s pts %lld lines %lld polys %lld verts %lld", k, victim->GetClassName(),
                    a && a->GetMapper() ? a->GetMapper()->GetClassName() : "-", pd ? (long long)pd->GetNumberOfPoints() : -1,
                    pd ? (long long)pd->GetNumberOfLines() : -1, pd ? (long long)pd->GetNumberOfPolys() : -1,
                    pd ? (long long)pd->GetNumberOfVerts() : -1);
      what = buf;
    }
    std::vector<double> v;
    for (int i = 0; i < 60; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      scene.setTime(t += 0.15, 0.03);
      if (victim) victim->VisibilityOff();
      view.render();
      v.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(v.begin(), v.end());
    std::printf("%6.2f ms  %s\n", v[v.size() / 2], what.c_str());
  }
}
