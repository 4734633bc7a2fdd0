// Drift checks: the C# bindings must agree with include/cinecam.h in every function (name,
// return and parameter types and names, DllImport settings), struct (field order, types,
// offsets, size), enum value and constant. A new header function fails here until it is
// declared in NativeMethods.cs and used by the idiomatic layer in Cinecam.cs.
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Text.RegularExpressions;
using Cinecam.Native;

namespace Cinecam.Tests
{
    public static class DriftTests
    {
        static readonly Assembly Bindings = typeof(NativeMethods).Assembly;
        static readonly Dictionary<string, Type> Scalars = new Dictionary<string, Type>
        {
            { "float", typeof(float) }, { "double", typeof(double) },
            { "int8_t", typeof(sbyte) }, { "uint8_t", typeof(byte) }, { "int16_t", typeof(short) }, { "uint16_t", typeof(ushort) },
            { "int32_t", typeof(int) }, { "uint32_t", typeof(uint) }, { "int64_t", typeof(long) }, { "uint64_t", typeof(ulong) },
            { "size_t", typeof(UIntPtr) }, { "bool", typeof(byte) }, { "char", typeof(byte) }, { "void", typeof(void) },
        };

        static HeaderModel header;

        static HeaderModel Header
        {
            get { return header ?? (header = HeaderModel.Parse(File.ReadAllText(Paths.Header))); }
        }

        static Type NativeType(string name)
        {
            Type t = Bindings.GetType("Cinecam.Native." + name);
            if (t == null) throw new Exception("Cinecam.Native." + name + " is missing (declared in the header)");
            return t;
        }

        /// <summary>The C# type the raw layer must use for a C type (see the rules in NativeMethods.cs);
        /// <paramref name="function"/> is the function whose parameter it is (null for struct fields).</summary>
        static Type Expected(CType c, bool isReturn, string function = null)
        {
            if (isReturn && c.Pointers > 0) return typeof(IntPtr);
            if (Header.Opaque.Contains(c.Base))
            {
                // A mutable `struct H *` is the handle too, except in H's free function (IntPtr from ReleaseHandle).
                if (c.Pointers == 1) return c.Const || (function != null && !function.EndsWith("_free")) ? NativeType(c.Base) : typeof(IntPtr);
                if (c.Pointers == 2 && !c.Const) return NativeType(c.Base).MakeByRefType();
                throw new Exception("no C# mapping for " + c);
            }
            Type t;
            if (!Scalars.TryGetValue(c.Base, out t)) t = NativeType(c.Base);
            for (int i = 0; i < c.Pointers; i++) t = t.MakePointerType();
            return t;
        }

        static readonly Dictionary<Type, int> ScalarSizes = new Dictionary<Type, int>
        {
            { typeof(float), 4 }, { typeof(double), 8 }, { typeof(sbyte), 1 }, { typeof(byte), 1 }, { typeof(short), 2 },
            { typeof(ushort), 2 }, { typeof(int), 4 }, { typeof(uint), 4 }, { typeof(long), 8 }, { typeof(ulong), 8 },
            { typeof(UIntPtr), IntPtr.Size },
        };

        /// <summary>C's natural layout: each field at a multiple of its alignment, size padded to the largest.</summary>
        static void CLayout(string structName, out List<int> offsets, out int size, out int align)
        {
            offsets = new List<int>();
            int offset = 0;
            align = 1;
            foreach (var f in Header.Structs[structName])
            {
                int fsize, falign;
                if (Header.Structs.ContainsKey(f.Type.Base) && f.Type.Pointers == 0)
                {
                    List<int> unused;
                    CLayout(f.Type.Base, out unused, out fsize, out falign);
                }
                else
                {
                    fsize = f.Type.Pointers > 0 ? IntPtr.Size : ScalarSizes[Scalars[f.Type.Base]];
                    falign = fsize;
                }
                offset = (offset + falign - 1) / falign * falign;
                offsets.Add(offset);
                offset += fsize * Math.Max(1, f.ArrayLength);
                align = Math.Max(align, falign);
            }
            size = (offset + align - 1) / align * align;
        }

        [Test]
        static void EveryHeaderFunctionIsDeclaredWithMatchingTypes()
        {
            var declared = typeof(NativeMethods).GetMethods(BindingFlags.Public | BindingFlags.Static)
                .Where(m => (m.Attributes & MethodAttributes.PinvokeImpl) != 0).ToDictionary(m => m.Name);
            var errors = new List<string>();
            foreach (var f in Header.Functions)
            {
                MethodInfo m;
                if (!declared.TryGetValue(f.Name, out m)) { errors.Add(f.Name + ": not declared in NativeMethods"); continue; }
                var dll = (DllImportAttribute)m.GetCustomAttributes(typeof(DllImportAttribute), false).Single();
                if (dll.CallingConvention != CallingConvention.Cdecl || !dll.ExactSpelling || dll.Value != NativeMethods.Library
                    || (dll.EntryPoint ?? m.Name) != f.Name)
                    errors.Add(f.Name + ": DllImport must be (Library, Cdecl, ExactSpelling, no renamed EntryPoint)");
                if (m.ReturnType != Expected(f.Return, true))
                    errors.Add(string.Format("{0}: returns {1}, header says {2} (expected {3})", f.Name, m.ReturnType, f.Return, Expected(f.Return, true)));
                var ps = m.GetParameters();
                if (ps.Length != f.Params.Count) { errors.Add(string.Format("{0}: {1} parameters, header has {2}", f.Name, ps.Length, f.Params.Count)); continue; }
                for (int i = 0; i < ps.Length; i++)
                {
                    var c = f.Params[i];
                    var want = Expected(c.Type, false, f.Name);
                    if (ps[i].ParameterType != want)
                        errors.Add(string.Format("{0}({1}): {2}, header says {3} (expected {4})", f.Name, c.Name, ps[i].ParameterType, c.Type, want));
                    if (ps[i].Name != c.Name)
                        errors.Add(string.Format("{0}: parameter {1} is named {2}, header says {3}", f.Name, i, ps[i].Name, c.Name));
                    if (want.IsByRef && !ps[i].IsOut)
                        errors.Add(string.Format("{0}({1}): must be an out parameter", f.Name, c.Name));
                }
            }
            foreach (var name in declared.Keys.Except(Header.Functions.Select(f => f.Name)))
                errors.Add(name + ": declared in NativeMethods but not in the header (removed or renamed?)");
            Fail(errors);
        }

        [Test]
        static void EveryStructMatchesFieldForFieldAndByteForByte()
        {
            var errors = new List<string>();
            foreach (var s in Header.Structs)
            {
                Type t = NativeType(s.Key);
                if (!t.IsValueType || !t.IsLayoutSequential) { errors.Add(s.Key + ": must be a sequential struct"); continue; }
                var fields = t.GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic)
                    .OrderBy(f => Marshal.OffsetOf(t, f.Name).ToInt64()).ToList();
                if (fields.Count != s.Value.Count) { errors.Add(string.Format("{0}: {1} fields, header has {2}", s.Key, fields.Count, s.Value.Count)); continue; }
                List<int> offsets;
                int size, align;
                CLayout(s.Key, out offsets, out size, out align);
                for (int i = 0; i < fields.Count; i++)
                {
                    var c = s.Value[i];
                    var f = fields[i];
                    if (f.Name != c.Name) errors.Add(string.Format("{0}: field {1} is {2}, header says {3}", s.Key, i, f.Name, c.Name));
                    var want = Expected(c.Type, false);
                    var fixedBuffer = (FixedBufferAttribute)f.GetCustomAttributes(typeof(FixedBufferAttribute), false).FirstOrDefault();
                    if (c.ArrayLength > 0)
                    {
                        if (fixedBuffer == null || fixedBuffer.ElementType != want || fixedBuffer.Length != c.ArrayLength)
                            errors.Add(string.Format("{0}.{1}: must be `fixed {2} {1}[{3}]`", s.Key, c.Name, want, c.ArrayLength));
                    }
                    else if (fixedBuffer != null || f.FieldType != want)
                        errors.Add(string.Format("{0}.{1}: {2}, header says {3}", s.Key, c.Name, f.FieldType, c.Type));
                    long actual = Marshal.OffsetOf(t, f.Name).ToInt64();
                    if (actual != offsets[i]) errors.Add(string.Format("{0}.{1}: offset {2}, C puts it at {3}", s.Key, c.Name, actual, offsets[i]));
                }
                if (Marshal.SizeOf(t) != size) errors.Add(string.Format("{0}: {1} bytes, C has {2}", s.Key, Marshal.SizeOf(t), size));
            }
            Fail(errors);
        }

        [Test]
        static void EveryEnumValueMatchesInBothLayers()
        {
            var errors = new List<string>();
            foreach (var e in Header.Enums)
            {
                Type raw = NativeType(e.Key);
                string idiomaticName = "Cinecam." + Pascal(e.Key.Substring("cinecam_".Length));
                Type idiomatic = Bindings.GetType(idiomaticName);
                if (idiomatic == null) errors.Add(idiomaticName + " is missing (mirror of " + e.Key + ")");
                if (Enum.GetUnderlyingType(raw) != typeof(int)) errors.Add(e.Key + ": C enums are int-sized");
                string prefix = e.Key.ToUpperInvariant() + "_";
                foreach (var member in e.Value)
                {
                    if (!Enum.IsDefined(raw, member.Key) || Convert.ToInt64(Enum.Parse(raw, member.Key)) != member.Value)
                        errors.Add(string.Format("{0}.{1} must be {2}", raw.Name, member.Key, member.Value));
                    string pascal = Pascal(member.Key.StartsWith(prefix) ? member.Key.Substring(prefix.Length) : member.Key);
                    if (idiomatic != null && (!Enum.IsDefined(idiomatic, pascal) || Convert.ToInt64(Enum.Parse(idiomatic, pascal)) != member.Value))
                        errors.Add(string.Format("{0}.{1} must be {2}", idiomaticName, pascal, member.Value));
                }
                if (Enum.GetNames(raw).Length != e.Value.Count) errors.Add(e.Key + ": C# has members the header lacks");
                if (idiomatic != null && Enum.GetNames(idiomatic).Length != e.Value.Count) errors.Add(idiomaticName + ": has members the header lacks");
            }
            Fail(errors);
        }

        [Test]
        static void EveryConstantMatches()
        {
            var errors = new List<string>();
            foreach (var c in Header.Constants)
            {
                var field = typeof(NativeMethods).GetField(c.Key, BindingFlags.Public | BindingFlags.Static);
                if (field == null || !field.IsLiteral) { errors.Add(c.Key + ": missing const in NativeMethods"); continue; }
                if (Convert.ToInt64(field.GetRawConstantValue()) != c.Value)
                    errors.Add(string.Format("{0} is {1}, header says {2}", c.Key, field.GetRawConstantValue(), c.Value));
            }
            Fail(errors);
        }

        [Test]
        static void EveryOpaqueTypeIsASafeHandleFreedByItsFreeFunction()
        {
            var errors = new List<string>();
            foreach (var name in Header.Opaque)
            {
                Type t = NativeType(name);
                if (!typeof(SafeHandle).IsAssignableFrom(t)) errors.Add(name + ": must derive from SafeHandle");
                if (!Header.Functions.Any(f => f.Name == name + "_free")) errors.Add(name + ": the header has no " + name + "_free");
            }
            Fail(errors);
        }

        [Test]
        static void TheIdiomaticLayerWrapsEveryFunction()
        {
            string source = File.ReadAllText(Path.Combine(Paths.Repo, "bindings/csharp/src/Cinecam.cs"))
                + File.ReadAllText(Path.Combine(Paths.Repo, "bindings/csharp/src/NativeMethods.cs"));
            // Called, or passed as a method group (the network loaders take their constructors).
            var missing = Header.Functions.Where(f => !Regex.IsMatch(source, @"NativeMethods\." + f.Name + @"\b"))
                .Select(f => f.Name + ": not called by the idiomatic layer (Cinecam.cs) or a SafeHandle").ToList();
            Fail(missing);
        }

        [Test]
        static void TheParserSeesTheWholeHeader()
        {
            // Guards the guard: if the header's style changed so the parser skips items, the checks above would pass vacuously.
            string text = Regex.Replace(File.ReadAllText(Paths.Header), @"/\*.*?\*/", " ", RegexOptions.Singleline);
            int declared = Regex.Matches(text, @"\bcinecam_\w+\s*\(").Count;
            Assert.Equal(declared, Header.Functions.Count, "functions parsed vs 'cinecam_xxx(' occurrences in the header");
            int structs = Regex.Matches(text, @"typedef struct \w+ \{").Count;
            Assert.Equal(structs, Header.Structs.Count, "structs parsed");
        }

        static string Pascal(string snake)
        {
            return string.Concat(snake.ToLowerInvariant().Split('_').Where(p => p.Length > 0).Select(p => char.ToUpperInvariant(p[0]) + p.Substring(1)));
        }

        static void Fail(List<string> errors)
        {
            if (errors.Count > 0)
                throw new Exception("the C# bindings disagree with include/cinecam.h:\n    " + string.Join("\n    ", errors));
        }
    }
}
