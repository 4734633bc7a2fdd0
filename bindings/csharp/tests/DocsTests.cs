// XML docs: every type and member a caller can see (public, or protected in a public type) must
// have a non-empty <summary> in Cinecam.xml, the file bindings/csharp/build.sh writes next to
// Cinecam.dll. The compiler's CS1591 (an error there) already refuses a member with no doc comment;
// this test also catches a comment without a summary, and checks the file that ships is complete.
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.CompilerServices;
using System.Xml;
using Cinecam.Native;

namespace Cinecam.Tests
{
    public static class DocsTests
    {
        const BindingFlags Declared = BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance | BindingFlags.Static
            | BindingFlags.DeclaredOnly;

        [Test]
        static void EveryVisibleMemberHasASummary()
        {
            Assembly bindings = typeof(NativeMethods).Assembly;
            string xml = Path.ChangeExtension(bindings.Location, ".xml");
            if (!File.Exists(xml)) throw new Exception(xml + " is missing; build Cinecam.dll with bindings/csharp/build.sh");
            var doc = new XmlDocument();
            doc.Load(xml);
            var summaries = new Dictionary<string, string>();
            foreach (XmlElement member in doc.SelectNodes("/doc/members/member"))
            {
                XmlNode summary = member.SelectSingleNode("summary");
                summaries[member.GetAttribute("name")] = summary == null ? "" : summary.InnerText.Trim();
            }

            var visible = new List<string>();
            var missing = new List<string>();
            foreach (Type type in bindings.GetTypes().Where(Visible))
            {
                visible.Add("T:" + Name(type, false));
                string prefix = Name(type, false) + ".";
                foreach (FieldInfo f in type.GetFields(Declared).Where(f => (f.IsPublic || f.IsFamily || f.IsFamilyOrAssembly) && !f.IsSpecialName))
                    visible.Add("F:" + prefix + f.Name);
                foreach (PropertyInfo p in type.GetProperties(Declared).Where(p => p.GetAccessors(true).Any(Visible)))
                    visible.Add("P:" + prefix + p.Name + Parameters(p.GetIndexParameters()));
                foreach (EventInfo e in type.GetEvents(Declared).Where(e => Visible(e.GetAddMethod(true))))
                    visible.Add("E:" + prefix + e.Name);
                foreach (MethodInfo m in type.GetMethods(Declared).Where(m => Visible(m) && (!m.IsSpecialName || m.Name.StartsWith("op_"))))
                    visible.Add("M:" + prefix + m.Name + (m.IsGenericMethod ? "``" + m.GetGenericArguments().Length : "") + Parameters(m.GetParameters()));
                foreach (ConstructorInfo c in type.GetConstructors(Declared).Where(Visible))
                {
                    string id = "M:" + prefix + "#ctor" + Parameters(c.GetParameters());
                    // An implicit default constructor has no source to document (the compiler does not ask for one).
                    if (c.GetParameters().Length == 0 && !summaries.ContainsKey(id)) continue;
                    visible.Add(id);
                }
            }
            foreach (string id in visible)
            {
                string summary;
                if (!summaries.TryGetValue(id, out summary)) missing.Add(id + ": not in " + Path.GetFileName(xml));
                else if (summary.Length == 0) missing.Add(id + ": no <summary>");
            }
            if (missing.Count > 0)
                throw new Exception(missing.Count + " of " + visible.Count + " visible members lack docs:\n    " + string.Join("\n    ", missing));
            Assert.True(visible.Count > 300, "found the bindings' members (" + visible.Count + ")");
            Console.WriteLine("     {0} visible types and members, each with a <summary> in {1}", visible.Count, Path.GetFileName(xml));
        }

        static bool Visible(Type t)
        {
            if (t.IsDefined(typeof(CompilerGeneratedAttribute), false) || t.Name.Contains("<")) return false;
            if (!t.IsNested) return t.IsPublic;
            return (t.IsNestedPublic || t.IsNestedFamily || t.IsNestedFamORAssem) && Visible(t.DeclaringType);
        }

        static bool Visible(MethodBase m)
        {
            // Not filtered on [CompilerGenerated]: auto-property accessors carry it. Lambdas are private anyway.
            return m != null && (m.IsPublic || m.IsFamily || m.IsFamilyOrAssembly);
        }

        static string Parameters(ParameterInfo[] parameters)
        {
            return parameters.Length == 0 ? "" : "(" + string.Join(",", parameters.Select(p => Name(p.ParameterType, true))) + ")";
        }

        /// <summary>The documentation-comment ID form of a type (C# spec, "Processing the documentation file"):
        /// a definition as Name`N, a use as Name{Arg,...}; ` and `` for type and method parameters.</summary>
        static string Name(Type t, bool use)
        {
            if (t.IsGenericParameter) return (t.DeclaringMethod != null ? "``" : "`") + t.GenericParameterPosition;
            if (t.IsByRef) return Name(t.GetElementType(), use) + "@";
            if (t.IsPointer) return Name(t.GetElementType(), use) + "*";
            if (t.IsArray) return Name(t.GetElementType(), use) + "[" + new string(',', t.GetArrayRank() - 1) + "]";
            string name = t.Name;
            if (use && t.IsGenericType)
            {
                int tick = name.IndexOf('`');
                if (tick >= 0) name = name.Substring(0, tick);
                name += "{" + string.Join(",", t.GetGenericArguments().Select(a => Name(a, true))) + "}";
            }
            string outer = t.IsNested ? Name(t.DeclaringType, use) : t.Namespace;
            return string.IsNullOrEmpty(outer) ? name : outer + "." + name;
        }
    }
}
