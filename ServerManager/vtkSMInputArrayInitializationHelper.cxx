// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMInputArrayInitializationHelper.h"

#include "vtkObjectFactory.h"
#include "vtkPVXMLElement.h"
#include "vtkSMArrayListDomain.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMStringVectorProperty.h"

#include <string>

vtkStandardNewMacro(vtkSMInputArrayInitializationHelper);

namespace
{
/// The array name of an input-array property: element 4 of the 5 (idx, port, connection,
/// association, name), or the only element of a 2-element (association, name) form.
std::string ArrayName(vtkSMStringVectorProperty* p)
{
  const unsigned int n = p->GetNumberOfElements();
  const char* name = n > 0 ? p->GetElement(n - 1) : nullptr;
  return name ? name : "";
}
}

//------------------------------------------------------------------------------
void vtkSMInputArrayInitializationHelper::PostInitializeProxy(
  vtkSMProxy* proxy, vtkPVXMLElement* xml, vtkMTimeType)
{
  const char* name = xml ? xml->GetAttributeOrDefault("property", "Scalars") : "Scalars";
  auto* prop = vtkSMStringVectorProperty::SafeDownCast(proxy->GetProperty(name));
  // The initialization timestamp does not tell: the controller's own reset to the (blank)
  // domain default comes after it. A caller's choice, set before, is never blank.
  if (!prop || !ArrayName(prop).empty())
  {
    return; // set by the caller, or already chosen from an input that has run
  }
  auto* domain = prop->FindDomain<vtkSMArrayListDomain>();
  vtkSMPropertyHelper input(proxy, "Input", /*quiet=*/true);
  auto* source = vtkSMSourceProxy::SafeDownCast(input.GetAsProxy(0));
  if (!domain || !source)
  {
    return;
  }
  source->UpdatePipeline();
  domain->Update(nullptr);
  prop->ResetToDomainDefaults();
}

//------------------------------------------------------------------------------
void vtkSMInputArrayInitializationHelper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
