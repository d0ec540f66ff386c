// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSMInputArrayInitializationHelper
 * @brief chooses a filter's input array when it is created before its input has run
 *
 * ParaView fills an array-selection property (ArrayListDomain) from the input's data
 * information, which exists only once the input has executed. A filter made in Python right
 * after its reader (`MultiMaterialDualContouring(Input=reader)`) therefore got a blank
 * "Label Array", shown blank in the GUI and saved blank in states, although the filter then
 * contours the active scalars. This helper, named in the proxy's hints as
 *
 *   <InitializationHelper class="vtkSMInputArrayInitializationHelper" property="Scalars"/>
 *
 * runs when the proxy is created (vtkSMParaViewPipelineController::PostInitializeProxy): when
 * the property is still blank and was not set by the caller, it updates the input (the work
 * its first Update would do anyway) and resets the property to the domain's default, the
 * array the GUI would have chosen. A property the caller set (never blank) is not changed.
 */
#ifndef vtkSMInputArrayInitializationHelper_h
#define vtkSMInputArrayInitializationHelper_h

#include "MultiMaterialMeshingServerManagerModule.h"
#include "vtkSMProxyInitializationHelper.h"

class MULTIMATERIALMESHINGSERVERMANAGER_EXPORT vtkSMInputArrayInitializationHelper
  : public vtkSMProxyInitializationHelper
{
public:
  static vtkSMInputArrayInitializationHelper* New();
  vtkTypeMacro(vtkSMInputArrayInitializationHelper, vtkSMProxyInitializationHelper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void PostInitializeProxy(vtkSMProxy* proxy, vtkPVXMLElement* xml, vtkMTimeType ts) override;

protected:
  vtkSMInputArrayInitializationHelper() = default;
  ~vtkSMInputArrayInitializationHelper() override = default;

private:
  vtkSMInputArrayInitializationHelper(const vtkSMInputArrayInitializationHelper&) = delete;
  void operator=(const vtkSMInputArrayInitializationHelper&) = delete;
};

#endif
