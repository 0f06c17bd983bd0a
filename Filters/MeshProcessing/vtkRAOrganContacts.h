/**
 * \class vtkRAOrganContacts
 * \brief Makes the organs of one patient touch without interpenetrating, and measures how they
 * meet.
 *
 * Input 0 is a vtkMultiBlockDataSet with one closed, outward-oriented triangle surface per organ
 * (block names are the organs' names; an int field array "Label" gives the organ's label value).
 * Organs built apart from one label map overlap where their labels touch, by up to a millimetre
 * either way; with Separate on (the default), the vertices of each organ that lie inside another
 * are moved out of it, along the other's pseudonormal, to the Clearance beyond its surface. At
 * the first meeting each of the two goes a share of the way in proportion to its volume (a
 * millimetre costs a large organ less of its volume than a small one), so they meet between
 * their surfaces; each push fades over two rings of neighbours so the contact patch moves as one
 * piece. With the label map, where two labels share voxel faces the two surfaces are drawn
 * together across their gap, to a quarter voxel, and then the cracks left through the shared
 * faces are closed to a tenth of a voxel by the surfaces that miss them, never past the shared
 * face, never out of the angle bounds. Triangles that still cross without a vertex inside
 * step into their own organs. Rounds repeat until no vertex lies inside another and no triangles of
 * two organs cross (CGAL-exact tests), or MaximumRounds have run (a warning). Topology never
 * changes; point normals, now stale, are dropped.
 *
 * With the label map on optional input 1, the crack between each pair's surfaces is measured at
 * the centres of the voxel faces their labels share (the sum of the point's signed distances to
 * the two surfaces, 0 where they touch), and organs whose labels touch are a pair even where
 * their boxes do not meet.
 *
 * Output 0 is the blocks with their points moved; output 1 a vtkTable with a row per pair of
 * organs whose boxes meet: "OrganA", "OrganB", and before and after the separation the crossing
 * triangle pairs, the vertices of each inside the other and the deepest of them (mm), then the
 * shared boundary's "SharedPoints", "GapMean", "GapP95", "GapMaximum" (mm) and each organ's
 * largest move. GetContacts() returns the same rows.
 */
#ifndef vtkRAOrganContacts_h
#define vtkRAOrganContacts_h

#include "RapidAnatomyFiltersMeshProcessingModule.h"
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <string>
#include <vector>

class RAPIDANATOMYFILTERSMESHPROCESSING_EXPORT vtkRAOrganContacts
  : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkRAOrganContacts* New();
  vtkTypeMacro(vtkRAOrganContacts, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Move vertices until the organs are apart; off, only measure. Default on.
  vtkSetMacro(Separate, bool);
  vtkGetMacro(Separate, bool);
  vtkBooleanMacro(Separate, bool);
  ///@}

  ///@{
  /// How far apart touching organs end, mm: far above the rounding of float coordinates and far
  /// below a voxel. Default 0.05.
  vtkSetClampMacro(Clearance, double, 1e-4, 1.0);
  vtkGetMacro(Clearance, double);
  ///@}

  ///@{
  /// Rounds of pushes before giving up with a warning. Default 30.
  vtkSetClampMacro(MaximumRounds, int, 1, 1000);
  vtkGetMacro(MaximumRounds, int);
  ///@}

  /// How two organs meet, before and after the separation (after = before without it).
  struct Contact
  {
    std::string OrganA, OrganB;
    long long CrossingBefore = 0, AInsideBBefore = 0, BInsideABefore = 0;
    double DepthBefore = 0;
    long long CrossingAfter = 0, AInsideBAfter = 0, BInsideAAfter = 0;
    double DepthAfter = 0;
    long long SharedPoints = 0; ///< voxel faces the labels share (with a label map)
    double GapMean = 0, GapP95 = 0, GapMaximum = 0;
    double MoveA = 0, MoveB = 0; ///< each organ's largest vertex move, mm
  };
  /// The pairs of the last update whose boxes meet.
  const std::vector<Contact>& GetContacts() const { return this->Contacts; }
  /// Did the last update leave every pair apart?
  vtkGetMacro(Separated, bool);

  /// The contacts table (output 1).
  vtkDataObject* GetContactsOutput();

protected:
  vtkRAOrganContacts();
  ~vtkRAOrganContacts() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool Separate = true;
  double Clearance = 0.05;
  int MaximumRounds = 30;
  bool Separated = false;
  std::vector<Contact> Contacts;

private:
  vtkRAOrganContacts(const vtkRAOrganContacts&) = delete;
  void operator=(const vtkRAOrganContacts&) = delete;
};

#endif
